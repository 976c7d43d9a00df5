// Every lesson with its captions, for the sanitizers: a captioned still and a captioned
// 3-frame animation (GIF and MP4), in English and in Hungarian, so that FreeType, the
// layout and the panel run under ASan and UBSan for all fifteen lessons. The asan workflow
// runs it (tests/CMakeLists.txt, one entry per lesson: HOMOGEN_LESSON names it); elsewhere
// lessons.sizes and the captioned goldens check these pictures themselves.
#include "../support/lesson.hpp"

using namespace hg::test;

TEST_CASE("captions: a lesson's still and animation, captioned in English and Hungarian") {
  const char* name = std::getenv("HOMOGEN_LESSON");
  REQUIRE_MESSAGE(name, "HOMOGEN_LESSON names the lesson");
  for (const char* lang : {"en", "hu"}) {
    TempDir dir;
    INFO(name << " --lang " << lang);
    const std::vector<std::string> common = {lesson(name), "--size", "640x360", "--samples",
                                             "0",          "--lang", lang};
    std::vector<std::string> still = common;
    still.insert(still.end(), {"--out", (dir.path / "s.png").string(), "--json",
                               (dir.path / "s.json").string()});
    const Run r = run(still);
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const hg::json::Value text =
        hg::json::parse(slurp(dir.path / "s.json")).at("frames").at(0).at("text");
    CHECK(text.at(0).at("kind") == "title");
    CHECK(std::any_of(text.begin(), text.end(),
                      [](const hg::json::Value& t) { return t.at("kind") == "panel"; }));

    std::vector<std::string> animation = common;
    animation.insert(animation.end(), {"--frames", "3", "--anim", "gif,mp4", "--out",
                                       (dir.path / "a.png").string()});
    const Run a = run(animation);
    REQUIRE_MESSAGE(a.exit_code == 0, a.err);
    CHECK(frames_in(dir.path / "a.gif") == 3);
    CHECK(frames_in(dir.path / "a.mp4") == 3);
  }
}
