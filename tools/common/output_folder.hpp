#pragma once
// The one output writer of the PlaningKit tools. A tool's results appear in its output folder
// completely or not at all, and the tool never deletes anything it did not create:
//
//  1. Before the work starts, the target (--output) is checked. It may be missing, an empty
//     folder, or a previous output of the same tool (it holds the marker file
//     `.planingkit-output`, which lists every entry the tool wrote, and nothing else); the
//     last is replaced only with --overwrite. Anything else is refused as bad input (exit 2)
//     naming the path: a regular file or a symbolic link in the way, a folder holding other
//     files, the current folder or one holding it, a folder that holds one of the run's
//     inputs, a path whose folder cannot be created (read-only file system, /proc, /sys,
//     permissions).
//  2. The results are written into a staging folder beside the target,
//     `.<name>.planingkit-staging-<pid>`, on the same file system.
//  3. Commit() writes the marker and puts the staging folder in the target's place with one
//     rename (renameat2 RENAME_EXCHANGE when a previous output is replaced, so that there is
//     no instant without a complete output), then deletes the previous output's listed
//     entries and nothing else.
//  4. On every other exit path the staging folder is removed: an exception (the destructor),
//     SIGINT, SIGTERM or SIGHUP (InstallInterruptHandling), and, for a run killed outright
//     (SIGKILL, power cut), by the next run of the same tool on the same target, which
//     removes staging folders whose process no longer exists. The previous results are then
//     untouched, and ReportFailure says so.
//
// Write failures during the run or the commit (disk full, quota, I/O error) are
// libsim::WriteError, exit code 5 (exit_codes.hpp).

#include <mutex>
#include <string>
#include <vector>

namespace planing::tools {

struct OutputFolderOptions {
  /// Flag that named the target, for messages ("--output").
  std::string flag = "--output";
  /// Replace a previous output of the same tool (--overwrite).
  bool overwrite = false;
  /// Files and folders the run reads: a target that holds one of them is refused, whatever
  /// `overwrite` says, since replacing the target would delete an input.
  std::vector<std::string> inputs;
};

/// Name of the marker file an output folder holds.
inline constexpr const char* kOutputMarker = ".planingkit-output";

class OutputFolder {
 public:
  /// Checks the target and creates the staging folder (and any missing parent folders,
  /// which are removed again if the run fails). Throws libsim::InputError for a target that
  /// may not or cannot be used, libsim::WriteError when the disk refuses the staging folder.
  OutputFolder(const std::string& target, const std::string& tool, OutputFolderOptions options = {});
  /// Without Commit(): removes the staging folder and the parents it created.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Where the results go until Commit(): the staging folder, and `name` inside it.
  const std::string& staging() const { return staging_; }
  std::string Path(const std::string& name) const;
  /// The target as given on the command line.
  const std::string& target() const { return target_text_; }

  /// Puts the results in place (see above). Throws libsim::WriteError when the marker or
  /// the rename fails (the staging folder is then removed and the target untouched), and
  /// libsim::InputError when the target changed during the run into something that may not
  /// be replaced.
  void Commit();
  bool committed() const { return committed_; }

  /// Removes the staging folder now, from another thread (the interrupt handler). Callers
  /// hold the registry mutex (Registry()).
  void AbandonLocked();

 private:
  void CheckTarget(bool at_commit) const;
  void RemoveStaging();

  std::string target_text_;   // as given
  std::string target_;        // absolute, normalised, no trailing separator
  std::string parent_;
  std::string name_;
  std::string tool_;
  OutputFolderOptions options_;
  std::string staging_;
  std::vector<std::string> created_parents_;  // deepest last
  bool committed_ = false;
  bool abandoned_ = false;
};

/// The output folder in progress and what happened to the last one, shared by the tool's
/// main thread, the interrupt handler and ReportFailure.
struct OutputRegistry {
  std::mutex mutex;
  OutputFolder* active = nullptr;
  bool abandoned = false;      // the last folder was given up (not committed)
  std::string last_target;     // and its target and staging paths
  std::string last_staging;
  bool interrupted = false;
};
OutputRegistry& Registry();

/// Handles SIGINT, SIGTERM and SIGHUP on a thread of their own: the staging folder of the
/// output in progress is removed, one line says so, and the process ends by the same signal
/// (exit status 128 + N in a shell). SIGPIPE and SIGXFSZ are ignored, so that writing to a
/// closed pipe or beyond a file size limit fails with an error reported as such. Call it first
/// in main, before any other thread exists (the signals are blocked in every thread but
/// the handler's).
void InstallInterruptHandling(const char* tool);

}  // namespace planing::tools
