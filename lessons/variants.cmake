# Option sets worth a picture of their own, each as homogen_variant(NAME LESSON ARGS...):
# its still is in the gallery (out/variants/NAME.png, rendered by `render`) and its golden
# is tests/golden/NAME.png (tests golden.NAME.BACKEND).
homogen_variant(00_pipeline.clipped 00_pipeline --point -1,-1,1)
homogen_variant(02_rotation.pivot 02_rotation --axis z --pivot 1.8,1,0)
homogen_variant(03_scaling.mirror 03_scaling --s -1,1,1)
homogen_variant(03_scaling.frame 03_scaling --s 1.8,1,1 --frame 1,1,0)
homogen_variant(
  04_shear.h_prime
  04_shear
  --shear
  xz
  --s
  0.8
  --t
  0.5)
homogen_variant(04_shear.negative 04_shear --shear yx --s -1.2)
homogen_variant(
  05_composition.srt
  05_composition
  --order
  TRS,SRT
  --phi
  60
  --t
  1.5,0,1)
homogen_variant(
  06_rigid_normals.mirror
  06_rigid_normals
  --s
  -0.6,1.8,1
  --shear
  xy
  --h
  0.6)
homogen_variant(07_projection.stereo 07_projection --mode stereo)
homogen_variant(07_projection.asymmetric 07_projection --frustum -0.3,0.9,-0.4,0.5)
homogen_variant(08_gimbal_lock.no_lock 08_gimbal_lock --p 0)
homogen_variant(09_decomposition.reflection 09_decomposition --s 1.2,-0.8,1)
homogen_variant(09_decomposition.shear 09_decomposition --shear yx --h 0.7)
homogen_variant(10_axis_angle.tilted 10_axis_angle --axis 3,1,2 --phi -75)
homogen_variant(11_quaternion.full_turn 11_quaternion --phi 360)
homogen_variant(12_slerp.squad 12_slerp --keys
                0,1,0,120/0.07,0.9,-0.42,162/-0.06,-0.94,-0.34,161/0.05,-0.99,0.09,120 --t 0.4)
homogen_variant(12_slerp.euler 12_slerp --naive euler --t 0.3)
homogen_variant(13_rotate_to.near_opposite 13_rotate_to --s 1,0,0 --t -1,3e-7,0)
homogen_variant(13_rotate_to.opposite 13_rotate_to --s 0,1,0 --t 0,-2,0)
homogen_variant(14_skinning.candy_wrapper 14_skinning --bend 0 --twist 180)
