// Outputs as one transaction: checked as a set, written with every write checked, put in
// place all together or not at all, and never removing a file homogen did not write.
#include "../support/run.hpp"
#include "../support/video.hpp"
#include "base/error.hpp"
#include "io/frame_writer.hpp"
#include "io/output.hpp"
#include "io/stamp.hpp"

#include <doctest/doctest.h>

#include <OpenImageIO/imagebufalgo.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>

namespace fs = std::filesystem;
using hg::test::slurp;
using hg::test::TempDir;

namespace {

size_t entries(const fs::path& dir) {
  return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

void put(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

hg::OutputPlan files(std::vector<fs::path> paths) {
  hg::OutputPlan plan;
  for (const fs::path& p : paths) plan.files.push_back({"--out", p});
  return plan;
}

hg::OutputPlan animation(const fs::path& gif, const fs::path& frames) {
  hg::OutputPlan plan = files({gif});
  plan.frames = hg::OutputPath{"--out", frames};
  return plan;
}

// The OutputError the plan gives; "" if it gives none.
std::string refusal(const hg::OutputPlan& plan) {
  try {
    hg::Outputs outputs(plan);
  } catch (const hg::OutputError& e) {
    CHECK(e.code == hg::Exit::output);
    return e.what();
  }
  return "";
}

hg::Image grey_image(int width = 32) {
  hg::Image image(width, 16);
  std::fill(image.pixels.begin(), image.pixels.end(), 128);
  return image;
}

// A PNG as a frame of homogen's before the stamp: written by OpenImageIO, not Outputs.
void put_png(const fs::path& path, int width = 32) {
  const hg::Image grey = grey_image(width);
  OIIO::ImageBuf image(OIIO::ImageSpec(grey.width, grey.height, 3, OIIO::TypeDesc::UINT8),
                       const_cast<unsigned char*>(grey.pixels.data()));
  REQUIRE(image.write(path.string()));
}

// An animation of `frames` frames into `stem`/ and each of `files` (STEM.gif, STEM.mp4),
// committed; the OutputError's text if it is refused.
std::string animate(const fs::path& stem, int frames, const std::vector<std::string>& files,
                    std::vector<fs::path>* leftovers = nullptr) {
  hg::OutputPlan plan;
  for (const std::string& extension : files)
    plan.files.push_back({"--out", stem.string() + extension});
  plan.frames = hg::OutputPath{"--out", stem};
  try {
    hg::Outputs outputs(plan);
    std::vector<hg::Outputs::Animation> animations;
    for (const hg::OutputPath& file : plan.files)
      animations.push_back(outputs.animation(file.path, 30));
    for (int k = 0; k < frames; ++k) {
      outputs.write_frame(k, grey_image());
      for (auto& animation : animations) animation.add(grey_image());
    }
    for (auto& animation : animations) animation.close();
    outputs.commit();
    if (leftovers) *leftovers = outputs.leftovers();
  } catch (const hg::OutputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("output: a committed file appears under its final name only") {
  TempDir dir;
  const fs::path final_path = dir.path / "a.json";
  {
    hg::Outputs outputs(files({final_path}));
    outputs.write_text(final_path, "{}");
    CHECK_FALSE(fs::exists(final_path));
    outputs.commit();
  }
  CHECK(slurp(final_path) == "{}");
  CHECK(entries(dir.path) == 1);  // no temporary left beside it
}

TEST_CASE("output: an uncommitted output leaves nothing behind and the old file as it was") {
  TempDir dir;
  put(dir.path / "a.json", "old");
  {
    hg::Outputs outputs(animation(dir.path / "a.gif", dir.path / "a"));
    outputs.write_frame(0, grey_image());
  }  // as when the render fails after the files were started
  CHECK(entries(dir.path) == 1);
  {
    hg::Outputs outputs(files({dir.path / "a.json"}));
    outputs.write_text(dir.path / "a.json", "new");
  }
  CHECK(slurp(dir.path / "a.json") == "old");
  CHECK(entries(dir.path) == 1);
}

TEST_CASE("output: a committed file replaces the old one") {
  TempDir dir;
  put(dir.path / "a.json", "old");
  hg::Outputs outputs(files({dir.path / "a.json"}));
  outputs.write_text(dir.path / "a.json", "new");
  outputs.commit();
  CHECK(slurp(dir.path / "a.json") == "new");
  CHECK(entries(dir.path) == 1);
}

TEST_CASE("output: an animation replaces a frames folder of its own frames whole") {
  TempDir dir;
  const fs::path frames = dir.path / "anim";
  fs::create_directory(frames);
  put_png(frames / "frame_0099.png");
  hg::Outputs outputs(animation(dir.path / "anim.gif", frames));
  outputs.write_frame(0, grey_image());
  hg::Outputs::Animation gif = outputs.animation(dir.path / "anim.gif", 30);
  gif.add(grey_image());
  gif.close();
  outputs.commit();
  CHECK(fs::exists(frames / "frame_0000.png"));
  CHECK_FALSE(fs::exists(frames / "frame_0099.png"));
  CHECK(entries(dir.path) == 2);  // anim.gif and anim/
}

TEST_CASE("output: a folder holding anything but frames is the user's and is refused") {
  TempDir dir;
  const fs::path notes = dir.path / "notes";
  fs::create_directories(notes / "sub");
  put(notes / "thesis.txt", "years of work");
  put_png(notes / "frame_0000.png");
  const auto before = hg::test::snapshot(dir.path);
  const std::string why = refusal(animation(dir.path / "notes.gif", notes));
  CHECK(why.find(notes.string()) != std::string::npos);
  CHECK(hg::test::snapshot(dir.path) == before);

  fs::remove_all(notes / "sub");  // a file alone is the user's as well
  CHECK(refusal(animation(dir.path / "notes.gif", notes)).find("thesis.txt") !=
        std::string::npos);
  fs::remove(notes / "thesis.txt");  // only frames: the folder may be replaced
  CHECK(refusal(animation(dir.path / "notes.gif", notes)).empty());
  put(notes / "frame_0000.png", "a frame");  // a frame's name, but notes in it
  CHECK(refusal(animation(dir.path / "notes.gif", notes))
            .find("frame_0000.png is not a whole PNG") != std::string::npos);
  CHECK(slurp(notes / "frame_0000.png") == "a frame");
}

TEST_CASE(
    "output: a folder from before the stamp is adopted only if it is one animation's frames") {
  TempDir dir;
  const fs::path frames = dir.path / "anim";
  fs::create_directory(frames);
  put_png(frames / "frame_00000.png");  // five digits: homogen writes four
  const auto before = hg::test::snapshot(dir.path);
  CHECK(animate(frames, 2, {}).find("frame_00000.png, which is not a frame homogen writes") !=
        std::string::npos);
  fs::remove(frames / "frame_00000.png");
  put_png(frames / "frame_0000.png");
  put_png(frames / "frame_0001.png", 64);  // another size: not one animation
  CHECK(animate(frames, 2, {}).find("frame_0001.png is 64x16 but frame_0000.png is 32x16") !=
        std::string::npos);
  put_png(frames / "frame_0001.png");
  const std::string png = slurp(frames / "frame_0001.png");
  put(frames / "frame_0001.png", png.substr(0, png.size() - 20));  // cut short
  CHECK(animate(frames, 2, {}).find("frame_0001.png is not a whole PNG") != std::string::npos);
  put_png(frames / "frame_0001.png");
  CHECK(animate(frames, 3, {}).empty());
  CHECK(entries(frames) == 4);  // its 3 frames and the stamp
  CHECK(fs::exists(frames / hg::stamp::file_name));
}

TEST_CASE(
    "output: the stamp lists every file of the run; a folder it does not vouch for is "
    "refused") {
  TempDir dir;
  const fs::path frames = dir.path / "anim";
  REQUIRE(animate(frames, 3, {".gif"}).empty());
  const std::optional<hg::stamp::Stamp> written = hg::stamp::read(frames);
  REQUIRE(written);
  REQUIRE(written->frames.size() == 3);
  CHECK(written->frames[2].name == "frame_0002.png");
  CHECK(hg::stamp::matches(written->frames[2], frames / "frame_0002.png"));
  REQUIRE(written->beside.size() == 1);
  CHECK(written->beside[0].name == "anim.gif");
  CHECK(hg::stamp::matches(written->beside[0], dir.path / "anim.gif"));
  CHECK(animate(frames, 2, {".gif"}).empty());  // its own folder: replaced whole
  CHECK(entries(frames) == 3);

  put(frames / "notes.txt", "mine");  // something added
  auto before = hg::test::snapshot(dir.path);
  CHECK(animate(frames, 2, {".gif"}).find("notes.txt, which homogen did not write") !=
        std::string::npos);
  CHECK(hg::test::snapshot(dir.path) == before);
  fs::remove(frames / "notes.txt");
  put_png(frames / "frame_0001.png");  // a frame replaced by another picture
  before = hg::test::snapshot(dir.path);
  CHECK(
      animate(frames, 2, {".gif"}).find("frame_0001.png was changed after homogen wrote it") !=
      std::string::npos);
  put_png(frames / "frame_0002.png");  // a frame the stamp does not list
  CHECK(animate(frames, 2, {".gif"}).find("frame_0002.png, which homogen did not write") !=
        std::string::npos);
  CHECK(hg::test::snapshot(dir.path).size() == before.size() + 1);
  put(frames / hg::stamp::file_name, "{\"homogen\": ");  // a damaged stamp
  CHECK(animate(frames, 2, {".gif"}).find("its stamp .homogen.json is damaged") !=
        std::string::npos);
}

TEST_CASE(
    "output: a re-run removes the animation file of the run before that it does not write") {
  TempDir dir;
  const fs::path frames = dir.path / "x";
  put(dir.path / "x.json", "the user's --json");
  REQUIRE(animate(frames, 4, {".gif", ".mp4"}).empty());
  std::vector<fs::path> kept;
  REQUIRE(animate(frames, 2, {".gif"}, &kept).empty());
  CHECK_FALSE(fs::exists(dir.path / "x.mp4"));  // the stamp listed it, unchanged: removed
  CHECK(kept.empty());
  CHECK(slurp(dir.path / "x.json") == "the user's --json");
  CHECK(entries(dir.path) == 3);  // x/, x.gif, x.json

  REQUIRE(animate(frames, 2, {".gif", ".mp4"}).empty());
  put(dir.path / "x.mp4", "a video of the user's own");  // replaced after the run
  REQUIRE(animate(frames, 2, {".gif"}, &kept).empty());
  CHECK(slurp(dir.path / "x.mp4") == "a video of the user's own");
  CHECK(kept == std::vector<fs::path>{dir.path / "x.mp4"});
  REQUIRE(animate(frames, 2, {".mp4"}, &kept).empty());  // the GIF-only run's GIF: removed
  CHECK_FALSE(fs::exists(dir.path / "x.gif"));
  CHECK(kept.empty());
}

TEST_CASE("output: a frames folder that is a file or a symbolic link is refused") {
  TempDir dir;
  put(dir.path / "anim", "a file");
  CHECK_FALSE(refusal(animation(dir.path / "anim.gif", dir.path / "anim")).empty());
  fs::create_directory(dir.path / "elsewhere");
  fs::create_directory_symlink(dir.path / "elsewhere", dir.path / "link");
  CHECK_FALSE(refusal(animation(dir.path / "link.gif", dir.path / "link")).empty());
}

TEST_CASE("output: two outputs on one path, or one inside another, are refused") {
  TempDir dir;
  fs::create_directory(dir.path / "sub");
  fs::create_directory_symlink(dir.path / "sub", dir.path / "alias");
  CHECK(refusal(files({dir.path / "same.png", dir.path / "same.png"})).find("same file") !=
        std::string::npos);
  CHECK_FALSE(
      refusal(files({dir.path / "sub" / "x.png", dir.path / "alias" / "x.png"})).empty());
  CHECK_FALSE(refusal(files({dir.path / "x.png", dir.path / "sub" / ".." / "x.png"})).empty());
  hg::OutputPlan nested = animation(dir.path / "sub.gif", dir.path / "sub");
  nested.files.push_back({"--json", dir.path / "sub" / "x.json"});
  CHECK(refusal(nested).find("inside") != std::string::npos);
  CHECK(entries(dir.path / "sub") == 0);
}

TEST_CASE("output: a missing directory is an output error naming the path") {
  const std::string why = refusal(files({"/nonexistent-homogen/x.png"}));
  CHECK(why.find("/nonexistent-homogen/x.png") != std::string::npos);
}

TEST_CASE("output: a directory in place of the file is an output error") {
  TempDir dir;
  fs::create_directory(dir.path / "x.png");
  CHECK(refusal(files({dir.path / "x.png"})).find("is a directory") != std::string::npos);
}

TEST_CASE("output: a device, a FIFO or a symbolic link in place of the file is refused") {
  TempDir dir;
  mkfifo((dir.path / "fifo.png").c_str(), 0600);  // as /dev/null would be: not a file
  CHECK(refusal(files({dir.path / "fifo.png"})).find("not a regular file") !=
        std::string::npos);
  put(dir.path / "target.png", "the user's");
  fs::create_symlink(dir.path / "target.png", dir.path / "link.png");
  CHECK(refusal(files({dir.path / "link.png"})).find("symbolic link") != std::string::npos);
  CHECK(slurp(dir.path / "target.png") == "the user's");
  CHECK(fs::is_symlink(dir.path / "link.png"));
  CHECK(entries(dir.path) == 3);
}

TEST_CASE("output: a directory the plan may create is removed again if nothing is committed") {
  TempDir dir;
  hg::OutputPlan plan = files({dir.path / "out" / "a.png"});
  plan.may_create = dir.path / "out";
  {
    hg::Outputs outputs(plan);
    CHECK(fs::is_directory(dir.path / "out"));
  }
  CHECK_FALSE(fs::exists(dir.path / "out"));
  {
    hg::Outputs outputs(plan);
    outputs.write_png(dir.path / "out" / "a.png", grey_image());
    outputs.commit();
  }
  CHECK(fs::exists(dir.path / "out" / "a.png"));
}

TEST_CASE("output: a file name of 254 bytes can be written") {
  TempDir dir;
  const fs::path long_name = dir.path / (std::string(250, 'n') + ".png");
  hg::Outputs outputs(files({long_name}));
  outputs.write_png(long_name, grey_image());
  outputs.commit();
  CHECK(fs::file_size(long_name) > 0);
}

TEST_CASE("output: a failed step of the commit undoes the steps before it") {
  TempDir dir;
  put(dir.path / "a.json", "old a");
  put(dir.path / "b.json", "old b");
  hg::Outputs outputs(files({dir.path / "a.json", dir.path / "b.json"}));
  outputs.write_text(dir.path / "a.json", "new a");
  outputs.write_text(dir.path / "b.json", "new b");
  for (const auto& item : fs::directory_iterator(dir.path))  // b's temporary goes missing
    if (item.path().filename().string().rfind(".b.json.homogen-", 0) == 0)
      fs::remove(item.path());
  CHECK_THROWS_AS(outputs.commit(), hg::OutputError);
  CHECK(slurp(dir.path / "a.json") == "old a");
  CHECK(slurp(dir.path / "b.json") == "old b");
}

TEST_CASE("output: a write over the file size limit is an error naming the output") {
  TempDir dir;
  put(dir.path / "big.json", "old");
  std::signal(SIGXFSZ, SIG_IGN);  // as signals::install does: the write fails with EFBIG
  rlimit saved{};
  getrlimit(RLIMIT_FSIZE, &saved);
  rlimit small = saved;
  small.rlim_cur = 1000;
  setrlimit(RLIMIT_FSIZE, &small);
  std::string why;
  {
    hg::Outputs outputs(files({dir.path / "big.json"}));
    try {
      outputs.write_text(dir.path / "big.json", std::string(5000, 'x'));
    } catch (const hg::OutputError& e) {
      why = e.what();
    }
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, SIG_DFL);
  CHECK(why == "cannot write " + (dir.path / "big.json").string() + ": File too large");
  CHECK(slurp(dir.path / "big.json") == "old");
  CHECK(entries(dir.path) == 1);
}

namespace {

// Frame k of a small animation: a grey ramp whose bright band moves with k.
hg::Image ramp(int k) {
  hg::Image image(48, 27);
  for (int y = 0; y < 27; ++y)
    for (int x = 0; x < 48; ++x) {
      const float v = (x == 4 + k) ? 1.0f : float(x) / 96.0f;
      unsigned char* p = image.at(x, y);
      p[0] = p[1] = static_cast<unsigned char>(std::lround(v * 255)), p[2] = 128;
    }
  return image;
}

// Writes `count` frames with `workers` PNG workers into dir/anim.gif, dir/anim.mp4 and
// dir/anim/.
void write_animation(const fs::path& dir, int count, int workers) {
  hg::OutputPlan plan = animation(dir / "anim.gif", dir / "anim");
  plan.files.push_back({"--out", dir / "anim.mp4"});
  hg::Outputs outputs(plan);
  hg::Outputs::Animation gif = outputs.animation(dir / "anim.gif", 30);
  hg::Outputs::Animation mp4 = outputs.animation(dir / "anim.mp4", 30);
  hg::FrameWriter writer(outputs, {&gif, &mp4}, workers, 2);
  for (int k = 0; k < count; ++k) writer.add(k, ramp(k));
  writer.finish();
  outputs.commit();
}

}  // namespace

TEST_CASE("output: an animation's files are the same for any number of workers") {
  TempDir one, three;
  write_animation(one.path, 12, 1);
  write_animation(three.path, 12, 3);
  CHECK(slurp(one.path / "anim.gif") == slurp(three.path / "anim.gif"));
  // The MP4: its frames in order, each as the other's (its bytes need not repeat under
  // load: video.hpp).
  const std::string mp4_one = slurp(one.path / "anim.mp4"),
                    mp4_three = slurp(three.path / "anim.mp4");
  const auto a = test_video::decode({mp4_one.begin(), mp4_one.end()});
  const auto b = test_video::decode({mp4_three.begin(), mp4_three.end()});
  REQUIRE(a.frames.size() == 12);
  REQUIRE(b.frames.size() == 12);
  for (size_t k = 0; k < 12; ++k) {
    size_t off = 0;
    for (size_t i = 0; i < a.frames[k].size(); ++i)
      off += std::abs(int(a.frames[k][i]) - int(b.frames[k][i])) > 24;
    CHECK_MESSAGE(off <= a.frames[k].size() / 2000, "frame " << k);
  }
  CHECK(entries(one.path / "anim") == 13);  // the frames and the stamp
  for (int k = 0; k < 12; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    CHECK(slurp(one.path / "anim" / name) == slurp(three.path / "anim" / name));
  }
}

TEST_CASE("output: a worker's write error reaches the GL thread, and nothing is left") {
  TempDir dir;
  put(dir.path / "anim.gif", "old");
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  getrlimit(RLIMIT_FSIZE, &saved);
  rlimit small = saved;
  small.rlim_cur = 3000;  // a few frames fit, the GIF soon does not
  setrlimit(RLIMIT_FSIZE, &small);
  std::string why;
  try {
    write_animation(dir.path, 40, 2);
  } catch (const hg::OutputError& e) {
    why = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, SIG_DFL);
  CHECK(why.find("File too large") != std::string::npos);
  CHECK(slurp(dir.path / "anim.gif") == "old");
  CHECK(entries(dir.path) == 1);
}
