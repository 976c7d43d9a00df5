// output.hpp: a lesson's outputs as one transaction: all of them appear, or none changes.
//
// 1. Plan: the whole set is checked before any work: every path distinct, none inside
//    another, its directory present and writable, no directory where a file goes, and
//    an animation's frames folder either new or homogen's own (below); any other folder
//    is the user's: exit 3, nothing touched.
// 2. Write: each output goes to a temporary ".NAME.homogen-XXXXXX" beside it; every write
//    and close is checked (a full disk or `ulimit -f` is an OutputError naming the
//    output, not the temporary) and each file is fsync'ed.
// 3. Commit: an animation's folder gets its stamp (stamp.hpp: every file the run wrote,
//    with its hash); each new output takes its place (an atomic exchange with the old one
//    where the filesystem has it); if one step fails, the steps before it are undone.
//    Only when all are in place are the directories fsync'ed and the old versions removed.
// Until commit, an interrupt or a crash removes the temporaries (signals.hpp); an
// Outputs destroyed without commit removes them too.
//
// A frames folder STEM/ is homogen's when its stamp lists every file in it, unchanged; a
// folder from before the stamp when it holds only frame_NNNN.png files (four digits) that
// decode as PNGs of one size. An animation owns STEM/, STEM.gif and STEM.mp4: a run that
// writes no STEM.gif (or .mp4) removes the one the old folder's stamp lists, if it is
// unchanged; one the stamp does not vouch for is kept and named in leftovers().
//
// The transaction is output.cpp; each file is written through checked_file.hpp, and
// frames_folder.hpp judges whether a frames folder is homogen's.
#pragma once

#include "base/image.hpp"
#include "io/encoders.hpp"
#include "io/signals.hpp"
#include "io/stamp.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hg {

namespace fs = std::filesystem;

// An output and the option that named it, for the messages ("--json x.png: ..."). A file
// the option only implies says what it is in `implied`, e.g. "the GIF that --out x.png
// implies" for x.gif.
struct OutputPath {
  std::string option;
  fs::path path;
  std::string implied = {};
};

struct OutputPlan {
  std::vector<OutputPath> files;       // each written whole
  std::optional<OutputPath> frames;    // an animation's folder of frame_NNNN.png
  std::optional<fs::path> may_create;  // a directory made if missing (the default out/)
};

class Outputs {
 public:
  // Checks the plan, then reserves the temporaries. OutputError, with nothing created,
  // if the plan cannot be carried out.
  explicit Outputs(const OutputPlan& plan);
  ~Outputs();  // without commit(): removes every temporary
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;

  // The content of one planned file.
  void write_text(const fs::path& file, std::string_view text);
  void write_png(const fs::path& file, const Image& image);
  // frame_NNNN.png in the planned frames folder.
  void write_frame(int index, const Image& image);

  // An animation in a planned file, a frame at a time in order, at a fixed frame rate:
  // by the file's extension, a GIF (".gif", gif.hpp) or an MP4 video (".mp4", video.hpp).
  class Animation {
   public:
    void add(const Image& frame);
    void close();  // before commit()
    Animation(Animation&&) noexcept;
    ~Animation();

   private:
    friend class Outputs;
    struct File;
    Animation(std::unique_ptr<File> file, std::string format, double fps);
    std::unique_ptr<File> file_;
    std::string format_;  // "gif" or "mp4"
    double fps_;
    std::unique_ptr<AnimationWriter>
        writer_;  // made with the first frame, which gives the size
  };
  Animation animation(const fs::path& file, double fps);

  // Puts every output in place, or none (see above).
  void commit();

  // After commit: an earlier run's animation files beside the frames folder that this run
  // did not write and whose stamp does not vouch for them, so they were kept.
  const std::vector<fs::path>& leftovers() const { return leftovers_; }

 private:
  struct Entry {
    fs::path final_path, temporary;
    signals::Kind kind;  // file, or the frames folder
    int watch = -1;      // the signal handler's slot
    bool is_folder() const { return kind == signals::Kind::folder; }
  };
  const Entry& entry(const fs::path& final_path) const;
  void discard_temporaries();

  void write_stamp(const Entry& folder) const;

  std::vector<Entry> entries_;
  struct Stale {
    fs::path path;
    stamp::File as_written;
  };
  std::vector<Stale> stale_;         // an earlier run's files, vouched for: removed at commit
  std::vector<fs::path> leftovers_;  // an earlier run's files, not vouched for: kept
  std::optional<fs::path> made_directory_;
  int made_watch_ = -1;
};

}  // namespace hg
