// The gallery in a browser: the small gallery of `gallery-test` (in the build tree: the
// first three lessons at 320x180, two-frame animations) opened by headless Chromium, as a
// lecturer's laptop opens out/index.html. What Chromium read (its DOM) names only local
// files, each there and decoding, links only to anchors that exist, shows every render of
// the manifest, and its first screen shows the pictures.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "../support/run.hpp"
#include "../support/video.hpp"
#include "io/json.hpp"

#include <OpenImageIO/imagebuf.h>
#include <doctest/doctest.h>
#include <gif_lib.h>

#include <map>
#include <regex>
#include <set>

namespace fs = std::filesystem;
using hg::test::Run;

namespace {

const fs::path gallery = HOMOGEN_GALLERY_TEST_DIR;
const fs::path manifest = HOMOGEN_GALLERY_TEST_MANIFEST;
const std::string chromium = HOMOGEN_CHROMIUM;  // setup.sh installs Debian's chromium
const char* const pages[] = {"index.html", "index.hu.html"};

// What headless Chromium made of a page: the DOM it built, and a screenshot of the first
// screen at 1280x1000, left in the build tree to look at (screenshot.index.png). One run
// per page, with a fresh profile and a time limit (a browser that hangs fails the test).
struct Browsed {
  std::string dom;
  fs::path screenshot;
};

const Browsed& browse(const std::string& page) {
  static std::map<std::string, Browsed> pages_seen;
  if (pages_seen.count(page)) return pages_seen[page];
  REQUIRE_MESSAGE(fs::exists(chromium), "no Chromium at " << chromium
                                                          << ": ./setup.sh --install-only "
                                                             "installs Debian's chromium");
  const fs::path shot = gallery / ("screenshot." + fs::path(page).stem().string() + ".png");
  hg::test::TempDir profile;
  const Run r = hg::test::run({"/usr/bin/timeout", "60", chromium, "--headless", "--no-sandbox",
                               "--disable-gpu", "--user-data-dir=" + profile.path.string(),
                               "--window-size=1280,1000", "--hide-scrollbars",
                               "--screenshot=" + shot.string(), "--dump-dom",
                               "file://" + (gallery / page).string()});
  REQUIRE_MESSAGE(r.exit_code == 0, "chromium exited with " << r.exit_code << ": " << r.err);
  return pages_seen[page] = {r.out, shot};
}

const std::string& dom(const std::string& page) { return browse(page).dom; }

// An attribute's value as written in the DOM: entities and %XX decoded.
std::string decoded(std::string value) {
  for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
           {"&quot;", "\""}, {"&#39;", "'"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
    for (size_t at; (at = value.find(entity)) != std::string::npos;)
      value.replace(at, entity.size(), c);
  std::string path;
  for (size_t i = 0; i < value.size(); ++i) {
    if (value[i] == '%' && i + 2 < value.size() && std::isxdigit(value[i + 1]) &&
        std::isxdigit(value[i + 2])) {
      path += char(std::stoi(value.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      path += value[i];
    }
  }
  return path;
}

// Every src, href and poster the DOM names (img, source, video, a, link), once each.
std::set<std::string> references(const std::string& html) {
  static const std::regex attribute(R"re(\s(?:src|href|poster)="([^"]*)")re");
  std::set<std::string> found;
  for (std::sregex_iterator m(html.begin(), html.end(), attribute), end; m != end; ++m)
    found.insert(decoded((*m)[1]));
  return found;
}

// Whether an image decodes whole: a PNG through OpenImageIO, a GIF (every frame) through
// giflib, an MP4 (every frame) through FFmpeg. Says why not in `why`.
bool decodes(const fs::path& file, std::string& why) {
  if (file.extension() == ".mp4") {
    const std::string bytes = hg::test::slurp(file);
    const test_video::Decoded video =
        test_video::decode(std::vector<unsigned char>(bytes.begin(), bytes.end()));
    if (video.frames.empty()) why = "no frame";
    return !video.frames.empty();
  }
  if (file.extension() == ".gif") {
    int error = 0;
    GifFileType* gif = DGifOpenFileName(file.c_str(), &error);
    if (!gif) return why = GifErrorString(error), false;
    const bool read = DGifSlurp(gif) == GIF_OK && gif->ImageCount >= 1;
    if (!read) why = GifErrorString(gif->Error);
    DGifCloseFile(gif, &error);
    return read;
  }
  OIIO::ImageBuf image(file.string());
  if (!image.read(0, 0, true)) return why = image.geterror(), false;
  return image.spec().width > 0;
}

uint32_t rgb(const OIIO::ImageBuf::ConstIterator<uint8_t>& p) {
  return uint32_t(std::lround(p[0] * 255)) << 16 | uint32_t(std::lround(p[1] * 255)) << 8 |
         uint32_t(std::lround(p[2] * 255));
}

std::string slurp_text(const fs::path& file) { return hg::test::slurp(file); }

}  // namespace

TEST_CASE("browser: each page names only local files, each there and decoding") {
  for (const std::string page : pages) {
    const std::set<std::string> names = references(dom(page));
    CHECK_MESSAGE(names.size() > 10, page << " names only " << names.size() << " files");
    for (const std::string& name : names) {
      INFO(page << " names " << name);
      // No network in class: a scheme (http:, https:, //host) is a failure.
      const bool remote = std::regex_search(name, std::regex("^([a-zA-Z][a-zA-Z0-9+.-]*:|//)"));
      CHECK_FALSE(remote);
      if (remote) continue;
      const std::string path = name.substr(0, name.find('#'));
      const fs::path target = path.empty() ? gallery / page : gallery / path;
      const bool there = fs::is_regular_file(target);
      CHECK_MESSAGE(there, target << " is missing");
      if (!there) continue;
      const std::string ext = target.extension().string();
      std::string why;
      if (ext == ".png" || ext == ".gif" || ext == ".mp4") {
        const bool whole = decodes(target, why);
        CHECK_MESSAGE(whole, target << " does not decode: " << why);
      }
      // An anchor must be in the file it points into (id="..." in the page or the guide).
      if (name.find('#') != std::string::npos) {
        const std::string anchor = name.substr(name.find('#') + 1);
        const std::string text = target == gallery / page ? dom(page) : slurp_text(target);
        CHECK_MESSAGE(text.find("id=\"" + anchor + "\"") != std::string::npos,
                      target << " has no anchor " << anchor);
      }
    }
  }
}

TEST_CASE("browser: each page shows every render of the manifest, in the slides' order") {
  const hg::json::Value lessons = hg::json::parse(hg::test::slurp(manifest)).at("lessons");
  for (const std::string page : pages) {
    const std::string& html = dom(page);
    size_t last = 0;  // where the previous lesson's section starts
    for (const hg::json::Value& lesson : lessons) {
      const std::string id = lesson.at("id").get<std::string>();
      const size_t at = html.find("<section class=\"lesson\" id=\"" + id + "\"");
      REQUIRE_MESSAGE(at != std::string::npos, page << " has no section for " << id);
      CHECK_MESSAGE(at > last, page << ": " << id << " is out of the slides' order");
      last = at;
      std::vector<std::string> files = {
          lesson.at(page == "index.hu.html" ? "still_hu" : "still").at("file"),
          lesson.at(page == "index.hu.html" ? "animation_hu" : "animation").at("file")};
      for (const hg::json::Value& variant : lesson.at("variants"))
        files.push_back(variant.at(page == "index.hu.html" ? "still_hu" : "still").at("file"));
      for (const std::string& file : files)
        CHECK_MESSAGE((html.find("<img src=\"" + file + "\"") != std::string::npos ||
                       html.find("<video src=\"" + file + "\"") != std::string::npos),
                      page << " does not show " << file);
    }
  }
}

TEST_CASE("browser: the Hungarian page's summaries and captions are not the English ones") {
  const auto all = [](const std::string& html, const std::string& start, const char* end) {
    std::vector<std::string> found;
    for (size_t at = html.find(start); at != std::string::npos; at = html.find(start, at + 1))
      found.push_back(html.substr(at, html.find(end, at) - at));
    return found;
  };
  for (const auto& [start, end] : {std::pair{std::string("<p class=\"summary\">"), "</p>"},
                                   {"<figcaption>", "</figcaption>"}}) {
    const std::vector<std::string> en = all(dom("index.html"), start, end),
                                   hu = all(dom("index.hu.html"), start, end);
    REQUIRE(en.size() == hu.size());
    CHECK_FALSE(en.empty());
    for (size_t k = 0; k < en.size(); ++k) CHECK_MESSAGE(en[k] != hu[k], hu[k]);
  }
}

TEST_CASE("browser: the first screen of each page shows the pictures, not a blank page") {
  for (const std::string page : pages) {
    OIIO::ImageBuf image(browse(page).screenshot.string());
    REQUIRE_MESSAGE(image.read(0, 0, true, OIIO::TypeDesc::UINT8), image.geterror());
    REQUIRE(image.spec().width == 1280);
    REQUIRE(image.spec().height == 1000);
    // Blank: every pixel the page's ground (the top-left pixel). Measured with the first
    // lesson's still missing, the text alone covers 9% of the screen in about 950 colours
    // (a few, with their antialiased edges); with the still, 64% in about 20,000.
    size_t ground = 0, pixels = 0;
    std::set<uint32_t> colours;
    const OIIO::ImageBuf::ConstIterator<uint8_t> corner(image, 0, 0);
    const uint32_t top_left = rgb(corner);
    for (OIIO::ImageBuf::ConstIterator<uint8_t> p(image); !p.done(); ++p, ++pixels) {
      colours.insert(rgb(p));
      if (rgb(p) == top_left) ++ground;
    }
    INFO(page << ": " << pixels - ground << " of " << pixels << " pixels are not the ground; "
              << colours.size() << " colours");
    CHECK(pixels - ground > pixels / 4);
    CHECK(colours.size() > 4000);
  }
}
