# Option sets worth a picture of their own, each as homogen_variant(NAME LESSON "english
# words" "magyar szavak" ARGS...): its still is in the gallery (out/variants/NAME.png and, in
# Hungarian, NAME.hu.png, rendered by `render`), named there by its words, and its golden is
# tests/golden/NAME.png (tests golden.NAME.BACKEND).
homogen_variant(00_pipeline.clipped 00_pipeline "a point outside the view volume: clipped"
                "a nézeti térfogaton kívüli pont: levágva" --point -1,-1,1)
homogen_variant(
  02_rotation.pivot
  02_rotation
  "about an axis through a pivot"
  "forgatás egy ponton átmenő tengely körül"
  --axis
  z
  --pivot
  1.8,1,0)
homogen_variant(03_scaling.mirror 03_scaling "a mirror: one negative factor"
                "tükrözés: egy negatív tényező" --s -1,1,1)
homogen_variant(
  03_scaling.frame
  03_scaling
  "scaling along a frame"
  "skálázás egy keret mentén"
  --s
  1.8,1,1
  --frame
  1,1,0)
homogen_variant(
  04_shear.h_prime
  04_shear
  "a shear of two coordinates"
  "két koordináta nyírása"
  --shear
  xz
  --s
  0.8
  --t
  0.5)
homogen_variant(
  04_shear.negative
  04_shear
  "a negative shear"
  "negatív nyírás"
  --shear
  yx
  --s
  -1.2)
homogen_variant(
  05_composition.srt
  05_composition
  "S after R: a shear"
  "S az R után: nyírással"
  --order
  TRS,SRT
  --phi
  60
  --t
  1.5,0,1)
homogen_variant(
  06_rigid_normals.mirror
  06_rigid_normals
  "a mirror with a shear"
  "tükrözés nyírással"
  --s
  -0.6,1.8,1
  --shear
  xy
  --h
  0.6)
homogen_variant(07_projection.stereo 07_projection "stereo: two eyes" "sztereó: két szem"
                --mode stereo)
homogen_variant(07_projection.asymmetric 07_projection "an asymmetric frustum"
                "aszimmetrikus csonka gúla" --frustum -0.3,0.9,-0.4,0.5)
homogen_variant(08_gimbal_lock.no_lock 08_gimbal_lock "no lock: p = 0"
                "nincs gimbal lock: p = 0" --p 0)
homogen_variant(09_decomposition.reflection 09_decomposition "a reflection: det < 0"
                "tükrözés: det < 0" --s 1.2,-0.8,1)
homogen_variant(
  09_decomposition.shear
  09_decomposition
  "with a shear"
  "nyírással"
  --shear
  yx
  --h
  0.7)
homogen_variant(
  10_axis_angle.tilted
  10_axis_angle
  "another axis, turning back"
  "másik tengely, visszafelé forgatva"
  --axis
  3,1,2
  --phi
  -75)
homogen_variant(11_quaternion.full_turn 11_quaternion "a full turn" "teljes fordulat" --phi 360)
homogen_variant(
  12_slerp.squad
  12_slerp
  "squad through four keys"
  "squad négy kulcson át"
  --keys
  0,1,0,120/0.07,0.9,-0.42,162/-0.06,-0.94,-0.34,161/0.05,-0.99,0.09,120
  --t
  0.4)
homogen_variant(
  12_slerp.euler
  12_slerp
  "against Euler angles"
  "Euler-szögekkel szemben"
  --naive
  euler
  --t
  0.3)
homogen_variant(
  13_rotate_to.near_opposite
  13_rotate_to
  "nearly opposite s and t"
  "közel ellentétes s és t"
  --s
  1,0,0
  --t
  -1,3e-7,0)
homogen_variant(
  13_rotate_to.opposite
  13_rotate_to
  "opposite s and t: a half turn"
  "ellentétes s és t: félfordulat"
  --s
  0,1,0
  --t
  0,-2,0)
homogen_variant(
  14_skinning.candy_wrapper
  14_skinning
  "the twist collapse (candy wrapper)"
  "a csavarás összeomlása (cukorkapapír)"
  --bend
  0
  --twist
  180)
