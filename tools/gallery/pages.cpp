// pages.cpp: the HTML of the gallery's pages, each text escaped and each path URL-encoded.
#include "pages.hpp"

#include <cctype>
#include <string_view>

namespace gallery {

namespace {

// The words of the page itself.
const Text page_title{"homogen: geometric transformations",
                      "homogen: geometriai transzformációk"};
const Text intro{
    "Each lesson's picture and animation in the slides' order, with the command that made "
    "it (run from the repository root). ",
    "A leckék képe és animációja a diák sorrendjében, alattuk a parancs, amely készítette "
    "(a tároló gyökeréből futtatva). "};
// The reading guide in the page's language.
const Text guide_file{"docs/lessons.md", "docs/lessons.hu.md"};
const Text other_page{"Magyarul", "In English"};
const Text keys{"← → previous / next lesson", "← → előző / következő lecke"};
const Text still_word{"Still", "Állókép"};
const Text animation_word{"Animation", "Animáció"};
const Text variants_word{"Variants", "Változatok"};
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

std::string section(const std::vector<LessonEntry>& lessons, size_t k, const std::string& lang,
                    const Links& links) {
  const LessonEntry& lesson = lessons[k];
  const std::string other = lang == "hu" ? "en" : "hu";
  const std::string name = heading(lesson, lang);
  std::string html = "<section class=\"lesson\" id=\"" + escape(lesson.id) + "\">\n<h2>" +
                     escape(name) + " <span class=\"other\" lang=\"" + other + "\">" +
                     escape(lesson.title.in(other)) + "</span></h2>\n";
  html += "<p class=\"formula\">" + escape(lesson.formula.in(lang)) + "</p>\n";
  html += "<p class=\"summary\">" + escape(lesson.summary.in(lang)) + "</p>\n";
  html += "<div class=\"pictures\">\n";
  html += figure(lang == "hu" ? lesson.still_hu : lesson.still,
                 name + ": " + still_word.in(lang), escape(still_word.in(lang)));
  html += figure(lang == "hu" ? lesson.animation_hu : lesson.animation,
                 name + ": " + animation_word.in(lang), escape(animation_word.in(lang)));
  html += "</div>\n<p class=\"links\">";
  const std::string source = "lessons/" + lesson.id + "/main.cpp";
  html += escape(source_word.in(lang)) + ": <a href=\"" + url(links.root + "/" + source) +
          "\">" + escape(source) + "</a>";
  if (lang == "hu" ? links.guide_hu : links.guide)
    html += " · <a href=\"" + url(links.root + "/" + guide_file.in(lang)) + "#" +
            url(lesson.id) + "\">" + escape(guide_word.in(lang)) + "</a>";
  html += "</p>\n";
  if (!lesson.variants.empty()) {
    html += "<h3>" + escape(variants_word.in(lang)) + "</h3>\n<div class=\"variants\">\n";
    for (const Variant& v : lesson.variants)
      html += figure(lang == "hu" ? v.still_hu : v.still, name + ": " + v.words.in(lang),
                     escape(v.words.in(lang)) + " · <code>" + escape(v.options) + "</code>");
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

}  // namespace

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

const char* const style = R"(html { font: 22px/1.4 "DejaVu Sans", "Noto Sans", sans-serif;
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

}  // namespace gallery
