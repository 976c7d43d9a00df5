// lesson.cpp: the lesson skeleton: options, the frame loop, the outputs, --about, --live.
#include "lesson/lesson.hpp"

#include "base/error.hpp"
#include "gl/context.hpp"
#include "gl/diagnose.hpp"
#include "gl/offscreen.hpp"
#include "io/encoders.hpp"
#include "io/frame_writer.hpp"
#include "io/output.hpp"
#include "io/picture_digest.hpp"
#include "io/png_process.hpp"
#include "io/signals.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

namespace hg {

namespace {

// What the run writes: a still, or an animation's files (first, in --anim's order) and
// frames folder (neither with --out none); the JSON.
OutputPlan plan_outputs(const CommonOptions& options) {
  OutputPlan plan;
  if (!options.picture) {
  } else if (options.frames >= 2) {
    const std::filesystem::path stem = options.out.parent_path() / options.out.stem();
    const std::string implies = " that --out " + options.out.string() + " implies";
    for (const std::string& format : options.animations)
      plan.files.push_back({"--out", stem.string() + "." + format,
                            std::string(format == "gif" ? "the GIF" : "the MP4") + implies});
    plan.frames = OutputPath{"--out", stem, "the frames folder" + implies};
  } else {
    plan.files.push_back({"--out", options.out});
  }
  if (options.json) plan.files.push_back({"--json", *options.json});
  if (options.out_is_default) plan.may_create = options.out.parent_path();
  return plan;
}

// The text over the picture: "01  Translation", the formula, the panel and the labels.
Caption caption(const LessonInfo& info, const Frame& frame) {
  const Text& formula = frame.formula() ? *frame.formula() : info.formula;
  return {info.id.substr(0, 2) + "  " + frame.translate(info.title), frame.translate(formula),
          frame.panel(), frame.labels()};
}

}  // namespace

Drawn draw_picture(const LessonInfo& info, const CommonOptions& options, int k, bool animated,
                   Renderer& renderer, Offscreen& target,
                   const std::function<void(Frame&)>& draw, bool panel, bool numbers) {
  Frame frame(options, k, animated, renderer);
  draw(frame);
  target.bind();
  frame.render();
  Drawn drawn{target.read_rgb(), {}};
  // Where objects were drawn, for the labels to keep off: read only for a frame that has one.
  const bool labelled =
      !options.plain && std::any_of(frame.labels().begin(), frame.labels().end(),
                                    [](const Label& l) { return !l.heading; });
  const Coverage objects = labelled ? target.read_coverage() : Coverage{};
  json::Value text = json::Value::array();  // where each piece of text ended up
  Caption text_of_frame = caption(info, frame);
  if (!panel) text_of_frame.panel.clear();
  if (!options.plain)
    for (const TextBox& box : draw_caption(drawn.image, text_of_frame, objects)) {
      if (!numbers) continue;
      text.push_back(json::Value::object(
          {{"kind", box.kind},
           {"text", box.text},
           {"box", json::Value::array({box.x, box.y, box.width, box.height})}}));
      if (box.kind == "label")  // how many of its pixels lie on a drawn object
        text.back()["on_objects"] = objects.count(box.x, box.y, box.width, box.height);
    }
  if (!numbers) return drawn;
  drawn.numbers = frame.to_json();
  drawn.numbers["text"] = std::move(text);
  drawn.numbers["picture"] =  // the picture as drawn, whether or not a file is written
      json::Value::object({{"width", drawn.image.width},
                           {"height", drawn.image.height},
                           {"crc32", picture_digest(drawn.image)}});
  return drawn;
}

namespace {

// Renders every frame into the outputs, each as soon as it is drawn; returns the frames'
// JSON.
json::Value render_frames(const LessonInfo& info, const CommonOptions& options, int samples,
                          const OutputPlan& plan, Outputs& outputs,
                          const std::function<void(Frame&)>& draw) {
  Offscreen target(options.width, options.height, samples);
  // Once the target is made (a size or sample count it refuses needs no encoder), while
  // the first frame is drawn (encoders.hpp).
  if (options.picture && !png_process_started()) preload_encoders();
  Renderer renderer;
  const bool animated = options.frames >= 2;
  std::vector<Outputs::Animation> animations;
  std::optional<FrameWriter> writer;  // an animation's PNGs and files, on worker threads
  if (plan.frames) {
    for (size_t a = 0; a < options.animations.size(); ++a)
      animations.push_back(outputs.animation(plan.files[a].path, options.fps));
    std::vector<Outputs::Animation*> each;
    for (Outputs::Animation& animation : animations) each.push_back(&animation);
    writer.emplace(outputs, std::move(each), FrameWriter::default_workers());
  }
  json::Value frames = json::Value::array();
  for (int k = 0; k < options.frames; ++k) {
    // The numbers (and the picture's digest) only for a --json that will hold them.
    Drawn drawn = draw_picture(info, options, k, animated, renderer, target, draw, true,
                               options.json.has_value());
    if (writer)
      writer->add(k, std::move(drawn.image));
    else if (options.picture)
      outputs.write_png(options.out, drawn.image);
    frames.push_back(std::move(drawn.numbers));
  }
  if (writer) writer->finish();
  return frames;
}

// The --json document: which lesson, on which renderer, and every frame's numbers.
json::Value document(const LessonInfo& info, const CommonOptions& options,
                     const GLContext& context, int samples, json::Value frames) {
  return json::Value::object(
      {{"lesson", info.id},
       {"renderer", json::Value::object({{"backend", context.backend_name()},
                                         {"gl_renderer", context.gl_renderer()},
                                         {"gl_version", context.gl_version()}})},
       {"size", json::Value::array({options.width, options.height})},
       {"samples", samples},
       {"frames", std::move(frames)}});
}

// --about=json: what a gallery or a script needs to name the lesson.
json::Value about(const LessonInfo& info, const std::vector<CommandLine::Binding*>& options) {
  const auto both = [](const Text& text) {
    return json::Value::object({{"en", text.en}, {"hu", text.hu}});
  };
  json::Value controls = json::Value::array();  // the live window's, one per lesson option
  for (const CommandLine::Binding* option : options)
    controls.push_back(
        json::Value::object({{"name", option->name}, {"label", both(option->label)}}));
  return json::Value::object({{"id", info.id},
                              {"title", both(info.title)},
                              {"formula", both(info.formula)},
                              {"summary", both(info.summary)},
                              {"options", std::move(controls)}});
}

}  // namespace

Lesson::Lesson(LessonInfo info)
    : CommandLine(info.id, info.summary.en), info_(std::move(info)) {}

int Lesson::run(int argc, char** argv, const std::function<void(Frame&)>& draw) {
  signals::install(info_.id.c_str());
  invoked_as_ = argc > 0 && argv[0] ? argv[0] : info_.id;
  const auto fail = [this](Exit code, const char* what) {  // one line, then the exit code
    std::cerr << info_.id << ": " << one_line(what) << "\n";
    return int(code);
  };
  try {
    const CommonOptions options = parse(argc, argv);
    if (options.help) {
      if (!std::cout.flush() || std::fflush(stdout) != 0)
        throw OutputError("cannot write --help to stdout");
      return 0;
    }
    if (options.about) {
      if (options.about_json)
        std::cout << json::dump(about(info_, lesson_options()));
      else
        std::cout << info_.id << "  " << info_.title.in("hu") << " (" << info_.title.in("en")
                  << "): " << info_.summary.en << "\n";
      if (!std::cout.flush()) throw OutputError("cannot write --about to stdout");
      return 0;
    }
    if (options.diagnose) return diagnose(info_.id, *options.diagnose);  // renders nothing
    for (const auto& rule : checks_) rule();
    if (options.live) return live(options, draw);  // live.cpp

    // Every output is checked and reserved before any work: a bad path fails fast and
    // touches nothing; a failure later removes what was reserved.
    const OutputPlan plan = plan_outputs(options);
    Outputs outputs(plan);
    // A still's PNG encoder loads beside the context and the drawing (png_process.hpp).
    if (options.picture && !plan.frames) start_png_process();

    GLContext context(options.backend, options.device);
    const int samples =
        options.samples_given ? options.samples : std::min(options.samples, max_samples());
    json::Value frames = render_frames(info_, options, samples, plan, outputs, draw);
    if (options.json)
      outputs.write_text(*options.json, json::dump(document(info_, options, context, samples,
                                                            std::move(frames))));
    outputs.commit();
    for (const std::filesystem::path& kept : outputs.leftovers())
      std::cerr << info_.id << ": kept " << kept.string()
                << ": this run did not write it, and no stamp shows it unchanged since "
                   "homogen wrote it (yours, or from an earlier run)\n";
    return 0;
  } catch (const Error& e) {
    return fail(e.code, e.what());
  } catch (const std::invalid_argument& e) {  // the slide math rejects these values
    return fail(Exit::usage, e.what());
  } catch (const std::domain_error& e) {  // e.g. a singular matrix from the options
    return fail(Exit::usage, e.what());
  } catch (const std::bad_alloc&) {
    return fail(Exit::resource, "out of memory");
  } catch (const std::exception& e) {
    return fail(Exit::resource, e.what());
  }
}

}  // namespace hg
