// manifest.cpp: the manifest's lessons read, each picture checked, each --about=json read.
#include "manifest.hpp"

#include "about.hpp"  // About
#include "shell.hpp"  // shell_line

#include "base/error.hpp"
#include "io/png_check.hpp"
#include "io/stamp.hpp"

#include <memory>
#include <optional>

namespace gallery {

namespace {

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

}  // namespace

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
    lesson.animation_hu = animation(entry.at("animation_hu"), dir);
    for (const Value& variant : entry.at("variants"))
      lesson.variants.push_back(
          {variant.at("name").get<std::string>(), shell_line(variant.at("options")),
           Text{variant.at("words").at("en").get<std::string>(),
                variant.at("words").at("hu").get<std::string>()},
           picture(variant.at("still"), dir), picture(variant.at("still_hu"), dir)});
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
    lesson.summary = both("summary");
    lessons.push_back(std::move(lesson));
  }
  return lessons;
}

}  // namespace gallery
