// Atomic outputs: nothing appears under the final name until commit().
#include "../support/run.hpp"
#include "error.hpp"
#include "output.hpp"

#include <doctest/doctest.h>

namespace fs = std::filesystem;
using hg::test::slurp;
using hg::test::TempDir;

namespace {
size_t entries(const fs::path& dir) {
  return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}
}  // namespace

TEST_CASE("output: a committed file appears under its final name only") {
  TempDir dir;
  const fs::path final_path = dir.path / "a.json";
  {
    hg::Outputs outputs;
    const fs::path temporary = outputs.file(final_path);
    hg::write_text("{}", temporary);
    CHECK_FALSE(fs::exists(final_path));
    outputs.commit();
  }
  CHECK(slurp(final_path) == "{}");
  CHECK(entries(dir.path) == 1);  // no temporary left beside it
}

TEST_CASE("output: an uncommitted file leaves nothing behind") {
  TempDir dir;
  {
    hg::Outputs outputs;
    hg::write_text("half", outputs.file(dir.path / "a.json"));
  }  // as when the render fails after the file was started
  CHECK(entries(dir.path) == 0);
}

TEST_CASE("output: an existing file is untouched unless the new one is committed") {
  TempDir dir;
  const fs::path final_path = dir.path / "a.json";
  hg::write_text("old", final_path);
  {
    hg::Outputs outputs;
    hg::write_text("new", outputs.file(final_path));
  }
  CHECK(slurp(final_path) == "old");
  {
    hg::Outputs outputs;
    hg::write_text("new", outputs.file(final_path));
    outputs.commit();
  }
  CHECK(slurp(final_path) == "new");
}

TEST_CASE("output: a committed directory replaces the old one whole") {
  TempDir dir;
  const fs::path frames = dir.path / "anim";
  fs::create_directory(frames);
  hg::write_text("stale", frames / "frame_0099.png");
  hg::Outputs outputs;
  const fs::path temporary = outputs.directory(frames);
  hg::write_text("fresh", temporary / "frame_0000.png");
  outputs.commit();
  CHECK(fs::exists(frames / "frame_0000.png"));
  CHECK_FALSE(fs::exists(frames / "frame_0099.png"));
  CHECK(entries(dir.path) == 1);
}

TEST_CASE("output: a missing directory is an output error naming the path") {
  hg::Outputs outputs;
  try {
    outputs.file("/nonexistent-homogen/x.png");
    FAIL("no error");
  } catch (const hg::OutputError& e) {
    CHECK(std::string(e.what()).find("/nonexistent-homogen/x.png") != std::string::npos);
    CHECK(e.code == hg::Exit::output);
  }
}

TEST_CASE("output: a directory in place of the file is an output error") {
  TempDir dir;
  fs::create_directory(dir.path / "x.png");
  hg::Outputs outputs;
  CHECK_THROWS_AS(outputs.file(dir.path / "x.png"), hg::OutputError);
}
