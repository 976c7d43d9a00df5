// The gallery a lecturer opens in class: DIR/index.html (English), DIR/index.hu.html
// (Hungarian) and their style sheet DIR/gallery.css, plain HTML over the renders.
//
//   homogen_gallery MANIFEST
//
// MANIFEST (written by homogen_renders in lessons/CMakeLists.txt) names the repository
// root, DIR, and for each lesson in the slides' order its pictures (relative to DIR), each
// with the command that made it, as typed from the repository root. Each lesson's
// --about=json gives its slide section's titles, its formula and its summary. Per lesson
// a page shows the slide section (Hungarian and English), the formula, the still and the
// animation, the commands, links to the source and the reading guide (docs/lessons.md,
// where present), and the variants with their options. Nothing is fetched from a network;
// the arrow keys step between lessons, and the links under each lesson do the same.
//
// The three files are one transaction (common/io/output.hpp): all are written, or none
// changes. Exit: 0 done; 2 a bad command line or manifest; 3 a page cannot be written;
// 4 a lesson's --about=json fails, a picture is missing or cannot be read, or an
// animation's MP4 and GIF are not of one run (the stamp of its frames folder, stamp.hpp).
#include "base/error.hpp"
#include "base/text.hpp"
#include "io/json.hpp"
#include "io/output.hpp"
#include "io/png_check.hpp"
#include "io/signals.hpp"
#include "io/stamp.hpp"

#include <sys/wait.h>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using hg::Text;
using hg::json::Value;

// One picture on the page: its file (relative to the page), its size in pixels, and the
// command that made it.
struct Picture {
  std::string file, command;
  int width = 0, height = 0;
};

struct Variant {
  std::string name, options;  // "02_rotation.pivot", "--axis z --pivot 1.8,1,0"
  Picture still;
};

struct LessonEntry {
  std::string id;  // "01_translation"
  Text title, formula;
  std::string summary;                 // English only, as --help says it
  Picture still, still_hu, animation;  // the animation's captions are English
  std::vector<Variant> variants;       // English captions
};

// The words of the page itself.
const Text page_title{"homogen: geometric transformations",
                      "homogen: geometriai transzformációk"};
const Text intro{
    "Each lesson's picture and animation in the slides' order, with the command that made "
    "it (run from the repository root). ",
    "A leckék képe és animációja a diák sorrendjében, alattuk a parancs, amely készítette "
    "(a tároló gyökeréből futtatva). "};
const Text other_page{"Magyarul", "In English"};
const Text keys{"← → previous / next lesson", "← → előző / következő lecke"};
const Text still_word{"Still", "Állókép"};
const Text animation_word{"Animation", "Animáció (angol feliratokkal)"};
const Text variants_word{"Variants", "Változatok (angol feliratokkal)"};
const Text source_word{"Source", "Forráskód"};
const Text guide_word{"Reading guide", "Olvasási útmutató"};
const Text previous_word{"previous", "előző"}, next_word{"next", "következő"};

// Text as HTML, in an element or in a quoted attribute.
std::string escape(std::string_view text) {
  std::string html;
  for (const char c : text) {
    switch (c) {
      case '&': html += "&amp;"; break;
      case '<': html += "&lt;"; break;
      case '>': html += "&gt;"; break;
      case '"': html += "&quot;"; break;
      case '\'': html += "&#39;"; break;
      default: html += c;
    }
  }
  return html;
}

// A relative path as a URL: every byte but letters, digits and -._~/ percent-encoded.
std::string url(std::string_view path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || std::string_view("-._~/").find(char(c)) != std::string_view::npos) {
      out += char(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// A word as a POSIX shell reads it back: quoted only where it has to be.
std::string shell_word(const std::string& word) {
  const std::string_view plain = "-_./,:=+@%";
  bool quote = word.empty();
  for (const unsigned char c : word)
    if (!std::isalnum(c) && plain.find(char(c)) == std::string_view::npos) quote = true;
  if (!quote) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string shell_line(const Value& words) {
  std::string line;
  for (const Value& word : words) line += (line.empty() ? "" : " ") + shell_word(word);
  return line;
}

// `program --about=json` (common/lesson/lesson.cpp writes it): started at once, so that every
// lesson starts up at the same time, and read back by read().
class About {
 public:
  explicit About(const fs::path& program)
      : command_(shell_word(program.string()) + " --about=json"),
        pipe_(popen(command_.c_str(), "r")) {
    if (!pipe_) throw hg::ResourceError("cannot run " + command_ + ": " + std::strerror(errno));
  }
  ~About() {
    if (pipe_) pclose(pipe_);
  }
  About(const About&) = delete;
  About& operator=(const About&) = delete;

  Value read() {
    std::string text;
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe_)) > 0;) text.append(buffer, n);
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (status != 0 || text.empty())
      throw hg::ResourceError(command_ + " failed (exit status " +
                              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) +
                              ")");
    try {
      return hg::json::parse(text);
    } catch (const hg::json::ParseError& e) {
      throw hg::ResourceError(command_ + " wrote no JSON: " + e.what());
    }
  }

 private:
  std::string command_;
  FILE* pipe_;
};

// A manifest entry {"file", "command"}: the picture must be there and readable.
Picture picture(const Value& render, const fs::path& dir) {
  Picture p{render.at("file").get<std::string>(), shell_line(render.at("command"))};
  const fs::path path = dir / p.file;
  const hg::PngCheck png = hg::check_png(path);  // the gallery's pictures are homogen's PNGs
  if (!png.fault.empty())
    throw hg::ResourceError("cannot read the picture " + path.string() + ": " + png.fault);
  p.width = png.width;
  p.height = png.height;
  return p;
}

// An animation as the page shows it: the MP4 and the GIF linked beside it, both there,
// readable and written by one run, as the stamp in their frames folder says (a later run
// with other --anim would otherwise leave an MP4 of another length beside the GIF).
Picture animation(const Value& render, const fs::path& dir) {
  Picture video{render.at("file").get<std::string>(), shell_line(render.at("command"))};
  const fs::path mp4 = dir / video.file, gif = fs::path(mp4).replace_extension(".gif");
  const fs::path folder = fs::path(mp4).replace_extension();
  for (const fs::path& file : {mp4, gif})
    if (!fs::is_regular_file(file))
      throw hg::ResourceError("the animation " + file.string() + " is missing");
  std::optional<hg::stamp::Stamp> run;
  try {
    run = hg::stamp::read(folder);
  } catch (const std::runtime_error& damaged) {
    throw hg::ResourceError(folder.string() + ": " + damaged.what());
  }
  for (const fs::path& file : {mp4, gif}) {
    const hg::stamp::File* listed = run ? run->find(file.filename().string(), false) : nullptr;
    if (!listed || !hg::stamp::matches(*listed, file))
      throw hg::ResourceError(file.string() + " is not from the run whose frames are in " +
                              folder.string() + " (render the animation again)");
  }
  // The stamp vouches that the frames are the video's, so the first gives its size (and
  // OpenImageIO's FFmpeg reader, which leaks, is not needed).
  Value first = render;
  first["file"] = (fs::path(video.file).replace_extension() / "frame_0000.png").string();
  const Picture frame = picture(first, dir);
  video.width = frame.width, video.height = frame.height;
  return video;
}

std::vector<LessonEntry> read_lessons(const Value& manifest, const fs::path& root,
                                      const fs::path& dir) {
  std::vector<std::unique_ptr<About>> abouts;
  for (const Value& entry : manifest.at("lessons"))
    abouts.push_back(std::make_unique<About>(
        root / entry.at("still").at("command").at(0).get<std::string>()));
  std::vector<LessonEntry> lessons;
  for (const Value& entry : manifest.at("lessons")) {
    LessonEntry lesson;
    lesson.id = entry.at("id").get<std::string>();
    lesson.still = picture(entry.at("still"), dir);
    lesson.still_hu = picture(entry.at("still_hu"), dir);
    lesson.animation = animation(entry.at("animation"), dir);
    for (const Value& variant : entry.at("variants"))
      lesson.variants.push_back({variant.at("name").get<std::string>(),
                                 shell_line(variant.at("options")),
                                 picture(variant.at("still"), dir)});
    const Value info = abouts[lessons.size()]->read();
    if (info.at("id") != lesson.id)
      throw hg::ResourceError("the --about=json of " + lesson.id + " names " +
                              info.at("id").dump());
    const auto both = [&info](const char* key) {
      return Text{info.at(key).at("en").get<std::string>(),
                  info.at(key).at("hu").get<std::string>()};
    };
    lesson.title = both("title");
    lesson.formula = both("formula");
    lesson.summary = info.at("summary").get<std::string>();
    lessons.push_back(std::move(lesson));
  }
  return lessons;
}

// A picture that opens full size when clicked, its caption, and the command under it. An
// MP4 is a video the lecturer can pause and step through, with its GIF (the same command
// writes both) linked in the caption.
std::string figure(const Picture& p, const std::string& alt, const std::string& caption) {
  const std::string size =
      "width=\"" + std::to_string(p.width) + "\" height=\"" + std::to_string(p.height) + "\"";
  std::string html = "<figure>";
  std::string under = caption;
  if (fs::path(p.file).extension() == ".mp4") {
    const std::string gif = fs::path(p.file).replace_extension(".gif").string();
    html += "<video src=\"" + url(p.file) + "\" " + size +
            " controls loop muted autoplay playsinline preload=\"metadata\" title=\"" +
            escape(alt) + "\"></video>\n";
    under += " · <a href=\"" + url(gif) + "\">GIF</a>";
  } else {
    html += "<a href=\"" + url(p.file) + "\"><img src=\"" + url(p.file) + "\" alt=\"" +
            escape(alt) + "\" " + size + " loading=\"lazy\"></a>\n";
  }
  return html + "<figcaption>" + under + "</figcaption>\n<pre><code>" + escape(p.command) +
         "</code></pre></figure>\n";
}

// "01 Translation" in the page's language.
std::string heading(const LessonEntry& lesson, const std::string& lang) {
  return lesson.id.substr(0, 2) + " " + lesson.title.in(lang);
}

// Where the repository's files are, seen from the page: source and reading guide.
struct Links {
  std::string root;  // "..": DIR to the repository root
  bool guide;        // docs/lessons.md is there
};

std::string section(const std::vector<LessonEntry>& lessons, size_t k, const std::string& lang,
                    const Links& links) {
  const LessonEntry& lesson = lessons[k];
  const std::string other = lang == "hu" ? "en" : "hu";
  const std::string name = heading(lesson, lang);
  std::string html = "<section class=\"lesson\" id=\"" + escape(lesson.id) + "\">\n<h2>" +
                     escape(name) + " <span class=\"other\" lang=\"" + other + "\">" +
                     escape(lesson.title.in(other)) + "</span></h2>\n";
  html += "<p class=\"formula\">" + escape(lesson.formula.in(lang)) + "</p>\n";
  html += "<p class=\"summary\" lang=\"en\">" + escape(lesson.summary) + "</p>\n";
  html += "<div class=\"pictures\">\n";
  html += figure(lang == "hu" ? lesson.still_hu : lesson.still,
                 name + ": " + still_word.in(lang), escape(still_word.in(lang)));
  html += figure(lesson.animation, name + ": " + animation_word.in(lang),
                 escape(animation_word.in(lang)));
  html += "</div>\n<p class=\"links\">";
  const std::string source = "lessons/" + lesson.id + "/main.cpp";
  html += escape(source_word.in(lang)) + ": <a href=\"" + url(links.root + "/" + source) +
          "\">" + escape(source) + "</a>";
  if (links.guide)
    html += " · <a href=\"" + url(links.root + "/docs/lessons.md") + "#" + url(lesson.id) +
            "\">" + escape(guide_word.in(lang)) + "</a>";
  html += "</p>\n";
  if (!lesson.variants.empty()) {
    html += "<h3>" + escape(variants_word.in(lang)) + "</h3>\n<div class=\"variants\">\n";
    for (const Variant& v : lesson.variants)
      html +=
          figure(v.still, name + ": " + v.options, "<code>" + escape(v.options) + "</code>");
    html += "</div>\n";
  }
  html += "<nav class=\"step\">";
  if (k > 0)
    html += "<a rel=\"prev\" href=\"#" + url(lessons[k - 1].id) + "\">← " +
            escape(previous_word.in(lang)) + ": " + escape(heading(lessons[k - 1], lang)) +
            "</a>";
  if (k + 1 < lessons.size())
    html += "<a rel=\"next\" href=\"#" + url(lessons[k + 1].id) + "\">" +
            escape(next_word.in(lang)) + ": " + escape(heading(lessons[k + 1], lang)) +
            " →</a>";
  return html + "</nav>\n</section>\n";
}

// ← and → go to the previous and next lesson; without the script the links do.
const char* arrow_keys = R"(<script>
document.addEventListener("keydown", function (event) {
  if (event.altKey || event.ctrlKey || event.metaKey || event.shiftKey) return;
  if (event.key !== "ArrowLeft" && event.key !== "ArrowRight") return;
  var lessons = document.querySelectorAll("section.lesson"), at = -1;
  lessons.forEach(function (s, k) { if (s.getBoundingClientRect().top < 8) at = k; });
  var back = at >= 0 && lessons[at].getBoundingClientRect().top < -8;  // inside lesson `at`
  var to = event.key === "ArrowRight" ? at + 1 : (back ? at : at - 1);
  if (to < 0 || to >= lessons.length) return;
  lessons[to].scrollIntoView();
  event.preventDefault();
});
</script>
)";

std::string page(const std::vector<LessonEntry>& lessons, const std::string& lang,
                 const Links& links) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"" + lang +
      "\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>" +
      escape(page_title.in(lang)) +
      "</title>\n<link rel=\"stylesheet\" href=\"gallery.css\">\n</head>\n"
      "<body>\n<header>\n<h1>" +
      escape(page_title.in(lang)) + "</h1>\n<p>" + escape(intro.in(lang));
  html += std::string("<a href=\"") + (lang == "hu" ? "index.html" : "index.hu.html") +
          "\" lang=\"" + (lang == "hu" ? "en" : "hu") + "\">" + escape(other_page.in(lang)) +
          "</a></p>\n<nav class=\"contents\"><ol>\n";
  for (const LessonEntry& lesson : lessons)
    html += "<li><a href=\"#" + url(lesson.id) + "\">" + escape(heading(lesson, lang)) +
            "</a></li>\n";
  html +=
      "</ol></nav>\n<p class=\"keys\">" + escape(keys.in(lang)) + "</p>\n</header>\n<main>\n";
  for (size_t k = 0; k < lessons.size(); ++k) html += section(lessons, k, lang, links);
  return html + "</main>\n" + arrow_keys + "</body>\n</html>\n";
}

// For a projector: large dark type on a light page; the still and the animation each as
// wide as the screen (side by side from 1800 px), the variants two by two.
const char* style = R"(html { font: 22px/1.4 "DejaVu Sans", "Noto Sans", sans-serif;
       color: #111; background: #fcfcfa; }
body { max-width: 1860px; margin: 0 auto; padding: 0 1.2rem 3rem; }
h1 { font-size: 1.8rem; margin: 0.8rem 0 0.2rem; }
header p { margin: 0.2rem 0; }
nav.contents ol { display: flex; flex-wrap: wrap; gap: 0.1rem 1.2rem; margin: 0.4rem 0;
                  padding: 0; list-style: none; font-size: 0.85rem; }
p.keys { color: #444; font-size: 0.8rem; }
section.lesson { border-top: 5px solid #1d2b44; margin-top: 1.6rem; padding-top: 0.4rem; }
h2 { font-size: 1.9rem; margin: 0.2rem 0; }
h2 .other { font-weight: normal; color: #333; margin-left: 0.6rem; }
h3 { font-size: 1.4rem; margin: 1rem 0 0.3rem; }
p.formula { font-family: "DejaVu Sans Mono", monospace; font-size: 1.15rem;
            white-space: pre-wrap; background: #e8edf6; padding: 0.3rem 0.6rem;
            margin: 0.3rem 0; }
p.summary { margin: 0.2rem 0 0.6rem; }
.pictures, .variants { display: grid; gap: 1rem; }
.pictures { grid-template-columns: repeat(auto-fit, minmax(min(100%, 900px), 1fr)); }
.variants { grid-template-columns: repeat(auto-fill, minmax(min(100%, 560px), 1fr)); }
figure { margin: 0; }
img, video { display: block; width: 100%; height: auto; border: 1px solid #888; }
figcaption { font-weight: bold; margin: 0.2rem 0; }
pre { font-size: 0.72rem; background: #efefe8; color: #000; padding: 0.3rem 0.5rem; margin: 0;
      white-space: pre-wrap; overflow-wrap: break-word; }
a { color: #0b3d91; }
a:focus { outline: 3px solid #d55e00; }
nav.step { display: flex; justify-content: space-between; margin-top: 0.8rem; }
)";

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
                    fs::exists(root / "docs" / "lessons.md")};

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

int main(int argc, char** argv) {
  hg::signals::install("homogen_gallery");
  try {
    return run(argc, argv);
  } catch (const hg::Error& e) {
    std::cerr << "homogen_gallery: " << hg::one_line(e.what()) << "\n";
    return int(e.code);
  } catch (const std::exception& e) {
    std::cerr << "homogen_gallery: " << hg::one_line(e.what()) << "\n";
    return int(hg::Exit::resource);
  }
}
