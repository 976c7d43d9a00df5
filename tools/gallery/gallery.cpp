// gallery.cpp: homogen_gallery, the gallery a lecturer opens in class: DIR/index.html
// (English), DIR/index.hu.html (Hungarian) and their style sheet DIR/gallery.css, plain HTML
// over the renders.
//
//   homogen_gallery MANIFEST
//
// MANIFEST (written by homogen_renders in lessons/CMakeLists.txt) names the repository
// root, DIR, and for each lesson in the slides' order its pictures (relative to DIR), each
// with the command that made it, as typed from the repository root. Each lesson's
// --about=json gives its slide section's titles, its formula and its summary. Per lesson
// a page shows the slide section (Hungarian and English), the formula, the summary, the
// still and the animation, the commands, links to the source and the reading guide
// (docs/lessons.md, on the Hungarian page docs/lessons.hu.md, where present), and the
// variants named in words, with their options; the Hungarian page's pictures, animations
// and variants are the ones captioned in Hungarian. Nothing is fetched from a network;
// the arrow keys step between lessons, and the links under each lesson do the same.
//
// The three files are one transaction (common/io/output.hpp): all are written, or none
// changes. Exit: 0 done; 2 a bad command line or manifest; 3 a page cannot be written;
// 4 a lesson's --about=json fails, a picture is missing or cannot be read, or an
// animation's MP4 and GIF are not of one run (the stamp of its frames folder, stamp.hpp).
//
// The lessons come from manifest.hpp (their pictures and --about=json, about.hpp), the HTML
// from pages.hpp.
#include "manifest.hpp"  // read_lessons
#include "pages.hpp"     // page, style, Links

#include "base/error.hpp"
#include "io/json.hpp"
#include "io/output.hpp"
#include "io/signals.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

namespace gallery {

namespace {

int run(int argc, char** argv) {
  if (argc != 2)
    throw hg::UsageError("usage: homogen_gallery MANIFEST (see lessons/CMakeLists.txt)");
  const fs::path manifest_path = argv[1];
  std::ifstream in(manifest_path);
  if (!in) throw hg::UsageError("cannot read the manifest " + manifest_path.string());
  std::stringstream text;
  text << in.rdbuf();
  Value manifest;
  fs::path root, dir;
  try {
    manifest = hg::json::parse(text.str());
    root = manifest.at("root").get<std::string>();
    dir = manifest.at("dir").get<std::string>();
  } catch (const std::exception& e) {
    throw hg::UsageError(manifest_path.string() + " is not a gallery manifest: " + e.what());
  }
  std::vector<LessonEntry> lessons;
  try {
    lessons = read_lessons(manifest, root, dir);
  } catch (const Value::exception& e) {
    throw hg::ResourceError(manifest_path.string() +
                            " or a lesson's --about=json: " + e.what());
  }
  const Links links{fs::relative(root, dir).generic_string(),
                    fs::exists(root / "docs" / "lessons.md"),
                    fs::exists(root / "docs" / "lessons.hu.md")};

  hg::OutputPlan plan;
  for (const char* file : {"index.html", "index.hu.html", "gallery.css"})
    plan.files.push_back({"gallery", dir / file});
  hg::Outputs outputs(plan);
  outputs.write_text(dir / "index.html", page(lessons, "en", links));
  outputs.write_text(dir / "index.hu.html", page(lessons, "hu", links));
  outputs.write_text(dir / "gallery.css", style);
  outputs.commit();
  std::cout << "gallery: " << (dir / "index.html").string() << " and index.hu.html\n";
  return 0;
}

}  // namespace

}  // namespace gallery

int main(int argc, char** argv) {
  hg::signals::install("homogen_gallery");
  try {
    return gallery::run(argc, argv);
  } catch (const hg::Error& e) {
    std::cerr << "homogen_gallery: " << hg::one_line(e.what()) << "\n";
    return int(e.code);
  } catch (const std::exception& e) {
    std::cerr << "homogen_gallery: " << hg::one_line(e.what()) << "\n";
    return int(hg::Exit::resource);
  }
}
