// Golden-image check of one lesson on one backend:
//   golden NAME LESSON BACKEND GOLDEN_DIR WORK_DIR [--captioned] [-- LESSON_ARGS...]
// renders LESSON with --plain at 320x180 (plus LESSON_ARGS) and compares it with
// GOLDEN_DIR/NAME.png; --captioned renders the whole still at 1280x720 instead, title,
// formula, labels and panel included. Every backend is checked against the same golden, within the
// tests' limits: identical pixels (one Mesa renders the same on every backend,
// docs/HEADLESS.md), unless GOLDEN_DIR/NAME.txt states a looser limit with its reason on a
// line "limit MAX MEAN REASON". homogen-compare's defaults stay loose: other courses use
// them across Mesa versions.
// Exit: 0 pass, 1 fail (actual and diff images written to WORK_DIR), 77 backend missing
// (a failure in CI, unless tests/expected_skips.txt expects it: support/skip.hpp).
//
//   golden NAME LESSON BACKEND,BACKEND,... GOLDEN_DIR WORK_DIR --update [-- LESSON_ARGS...]
// renders on each backend, refuses (exit 1, the golden untouched) when they disagree
// beyond the limits, else says whether and how much the golden changes, writes
// WORK_DIR/NAME.update.png (old | new | difference × 4) where it does, and writes the
// golden and NAME.txt (the renderer, the font and FreeType it was made with). A golden
// whose pixels stay but whose bytes the lessons now write otherwise takes the new bytes.
//
// The check first renders with --out none: the --json's "picture" digest (CRC-32 of the
// pixels as drawn) equal to the golden's pixels' (decoded with libpng) is identical
// pixels, passed without writing a PNG. Otherwise, or where the limits allow a difference,
// the lesson writes its PNG: two files of the same bytes hold the same pixels, and else
// homogen-compare (HOMOGEN_COMPARE) measures them, as in another project's CI. So this
// program loads no OpenImageIO, and a pass costs a lesson's run that encodes nothing.
#include "../support/png.hpp"
#include "../support/run.hpp"
#include "../support/skip.hpp"
#include "io/json.hpp"
#include "io/picture_digest.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_SFNT_NAMES_H
#include FT_TRUETYPE_IDS_H

#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Limits {
  double max = 0, mean = 0;
  std::string reason = "one Mesa renders the same pixels on every backend";
};

// The limits NAME.txt states, or identical pixels.
Limits limits_of(const fs::path& info) {
  std::ifstream in(info);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    Limits l;
    if (words >> key && key == "limit" && words >> l.max >> l.mean) {
      std::getline(words >> std::ws, l.reason);
      return l;
    }
  }
  return {};
}

struct Render {
  fs::path image;
  std::string made_with;  // "llvmpipe (...) | 4.5 (Core Profile) Mesa 22.3.6"
  std::string pixels;     // the digest of the pixels drawn (--json's picture)
  int exit_code = 0;
  std::string err;
};

// What every render of a golden is given before its own arguments.
std::vector<std::string> fixed_args(bool captioned) {
  if (captioned) return {"--size", "1280x720"};
  return {"--plain", "--size", "320x180"};
}

// Renders NAME on BACKEND into WORK_DIR/NAME.BACKEND.png, or with `image` false into
// no image but the --json, whose picture digest `pixels` then gives.
Render render(const std::string& name, const std::string& lesson, const std::string& backend,
              const fs::path& work_dir, bool captioned, const std::vector<std::string>& extra,
              bool image = true) {
  Render r{work_dir / (name + "." + backend + ".png"), "", "", 0, ""};
  const fs::path json_file = work_dir / (name + "." + backend + ".json");
  std::vector<std::string> command = {
      lesson,   "--backend",       backend, "--out", image ? r.image.string() : "none",
      "--json", json_file.string()};
  for (const std::string& a : fixed_args(captioned)) command.push_back(a);
  command.insert(command.end(), extra.begin(), extra.end());
  const hg::test::Run run = hg::test::run(command);
  r.exit_code = run.exit_code, r.err = run.err;
  if (run.exit_code == 0) {
    const hg::json::Value doc = hg::json::parse(hg::test::slurp(json_file));
    const hg::json::Value& renderer = doc.at("renderer");
    r.made_with = renderer.at("gl_renderer").get<std::string>() + " | " +
                  renderer.at("gl_version").get<std::string>();
    r.pixels = doc.at("frames").at(0).at("picture").at("crc32").get<std::string>();
  }
  return r;
}

// The digest of a PNG's pixels, as --json's picture gives a render's.
std::string pixels_of(const fs::path& png) {
  return hg::picture_digest(hg::test::read_png(png));
}

bool same_bytes(const fs::path& a, const fs::path& b) {
  return hg::test::slurp(a) == hg::test::slurp(b);
}

// homogen-compare's verdict on `a` against `b` within `limits` (exit 0 within, 1 beyond,
// 3 unreadable) and its account, "max ... at pixel (x, y) channel c, N pixel(s) over it,
// mean ..."; it writes `diff` and `side_by_side` where they differ beyond the limits.
struct Verdict {
  int exit_code;
  std::string said;
};
Verdict compare(const fs::path& a, const fs::path& b, const Limits& limits,
                const std::vector<std::string>& outputs = {}) {
  const auto number = [](double x) {
    std::ostringstream text;
    text.precision(17);
    text << x;
    return text.str();
  };
  std::vector<std::string> command = {HOMOGEN_COMPARE, "--max", number(limits.max), "--mean",
                                      number(limits.mean)};
  command.insert(command.end(), outputs.begin(), outputs.end());
  command.insert(command.end(), {a.string(), b.string()});
  const hg::test::Run r = hg::test::run(command);
  std::string said = r.exit_code <= 1 ? r.out : r.err;  // the measurement, or why none
  while (!said.empty() && said.back() == '\n') said.pop_back();
  return {r.exit_code, said};
}

// Debian's fonts-dejavu-core and FreeType: what a captioned golden's text is drawn with,
// e.g. "DejaVu Sans Version 2.37, FreeType 2.12.1".
std::string font_and_freetype() {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) return "FreeType cannot start";
  FT_Int major = 0, minor = 0, patch = 0;
  FT_Library_Version(library, &major, &minor, &patch);
  std::string font = "no DejaVu Sans";
  FT_Face face = nullptr;
  if (FT_New_Face(library, "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", 0, &face) == 0) {
    font = std::string(face->family_name);
    for (FT_UInt i = 0, count = FT_Get_Sfnt_Name_Count(face); i < count; ++i) {
      FT_SfntName name;
      if (FT_Get_Sfnt_Name(face, i, &name) == 0 && name.name_id == TT_NAME_ID_VERSION_STRING &&
          name.platform_id == TT_PLATFORM_MACINTOSH) {
        font += " " + std::string(reinterpret_cast<const char*>(name.string), name.string_len);
        break;
      }
    }
    FT_Done_Face(face);
  }
  FT_Done_FreeType(library);
  return font + ", FreeType " + std::to_string(major) + "." + std::to_string(minor) + "." +
         std::to_string(patch);
}

int update(const std::string& name, const std::string& lesson, const std::string& backends,
           const fs::path& golden_dir, const fs::path& work_dir, bool captioned,
           const std::vector<std::string>& extra) {
  const fs::path golden = golden_dir / (name + ".png"), info = golden_dir / (name + ".txt");
  const Limits limits = limits_of(info);
  std::vector<Render> renders;
  for (size_t start = 0; start <= backends.size();) {
    const size_t comma = std::min(backends.find(',', start), backends.size());
    const std::string backend = backends.substr(start, comma - start);
    start = comma + 1;
    Render r = render(name, lesson, backend, work_dir, captioned, extra);
    if (r.exit_code != 0) {
      std::cerr << "refused: " << name << ": " << lesson << " on " << backend << " exited with "
                << r.exit_code << ": " << r.err;
      return 1;
    }
    renders.push_back(std::move(r));
  }
  const fs::path& fresh = renders[0].image;
  for (size_t i = 1; i < renders.size(); ++i) {
    if (same_bytes(renders[i].image, fresh)) continue;
    const Verdict v = compare(renders[i].image, fresh, limits);
    if (v.exit_code != 0) {
      std::cerr << "refused: " << name << ": " << renders[i].image << " and " << fresh
                << " disagree beyond the limits: " << v.said << "\n";
      return 1;
    }
  }
  if (fs::exists(golden)) {
    if (same_bytes(golden, fresh)) {
      std::cout << name << ": unchanged\n";  // its file and record stay as they are
      return 0;
    }
    const fs::path shown = work_dir / (name + ".update.png");
    const Verdict v =
        compare(golden, fresh, Limits{0, 0, ""}, {"--side-by-side", shown.string()});
    if (v.exit_code == 0) {
      // Another encoding of the same picture: the golden takes the lessons' bytes, so that
      // the check passes it without decoding (a run of homogen-compare saved).
      std::cout << name << ": unchanged pixels, re-encoded as the lessons write them\n";
      fs::copy_file(fresh, golden, fs::copy_options::overwrite_existing);
      return 0;
    }
    std::cout << name << ": changed: " << v.said << "; old | new | diff: " << shown << "\n";
  } else {
    std::cout << name << ": new\n";
  }
  fs::copy_file(renders[0].image, golden, fs::copy_options::overwrite_existing);
  std::string args;
  for (const std::string& a : fixed_args(captioned)) args += " " + a;
  for (const std::string& a : extra) args += " " + a;
  std::ofstream out(info);
  out << "lesson " << fs::path(lesson).filename().string() << "\nargs" << args << "\nmade with "
      << renders[0].made_with << " (backends " << backends << ")\n";
  if (captioned) out << "text " << font_and_freetype() << "\n";
  if (limits.max != 0 || limits.mean != 0)
    out << "limit " << limits.max << " " << limits.mean << " " << limits.reason << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: golden NAME LESSON BACKEND GOLDEN_DIR WORK_DIR [--update] "
                 "[--captioned] [-- ARGS]\n";
    return 2;
  }
  const std::string name = argv[1], lesson = argv[2], backend = argv[3];
  const fs::path golden_dir = argv[4], work_dir = argv[5];
  bool updating = false, captioned = false;
  std::vector<std::string> extra;
  for (int i = 6; i < argc; ++i) {
    if (std::string(argv[i]) == "--update")
      updating = true;
    else if (std::string(argv[i]) == "--captioned")
      captioned = true;
    else if (std::string(argv[i]) == "--")
      extra.assign(argv + i + 1, argv + argc), i = argc;
  }
  fs::create_directories(work_dir);
  try {
    if (updating) return update(name, lesson, backend, golden_dir, work_dir, captioned, extra);
  } catch (const std::runtime_error& e) {
    std::cerr << "refused: " << name << ": " << e.what() << "\n";
    return 1;
  }

  const fs::path golden = golden_dir / (name + ".png");
  const fs::path info = golden_dir / (name + ".txt");
  const Limits limits = limits_of(info);
  Render run = render(name, lesson, backend, work_dir, captioned, extra, false);
  if (run.exit_code == 0 && fs::exists(golden) && run.pixels == pixels_of(golden)) {
    std::cout << name << " on " << backend << ": the golden's pixels (CRC-32 " << run.pixels
              << "; limits max " << limits.max << ", mean " << limits.mean << ": "
              << limits.reason << ")\n";
    return 0;
  }
  if (run.exit_code == 0) run = render(name, lesson, backend, work_dir, captioned, extra);
  if (run.exit_code == 5) {
    const std::string why = "backend " + backend + " is not available here: " + run.err;
    if (const std::string refused = hg::test::refuse_skip("backend-" + backend, why);
        !refused.empty()) {
      std::cerr << "FAIL: " << refused;
      return 1;
    }
    std::cout << "skip: " << why;
    return 77;
  }
  if (run.exit_code != 0) {
    std::cerr << "FAIL: " << lesson << " exited with " << run.exit_code << ": " << run.err;
    return 1;
  }
  if (!fs::exists(golden)) {
    std::cerr << "FAIL: no golden " << golden
              << " (make one with: cmake --build --preset debug --target update-goldens)\n";
    return 1;
  }
  if (same_bytes(run.image, golden)) {
    std::cout << name << " on " << backend << ": the golden's bytes, so its pixels (limits max "
              << limits.max << ", mean " << limits.mean << ": " << limits.reason << ")\n";
    return 0;
  }
  const fs::path diff = work_dir / (name + "." + backend + ".diff.png");
  const Verdict v = compare(run.image, golden, limits, {"--diff", diff.string()});
  // As Magnum's CompareImage: where the worst pixel is, and how many are over the limit.
  std::cout << name << " on " << backend << ": " << v.said << " (" << limits.reason << ")\n";
  if (v.exit_code == 0) return 0;
  std::cerr << "FAIL: " << name << " differs from " << golden << "\n  golden " << info << ":\n"
            << hg::test::slurp(info) << "  this run: made with " << run.made_with
            << "\n  actual: " << run.image << "\n  diff:   " << diff << "\n";
  return 1;
}
