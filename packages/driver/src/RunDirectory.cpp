//! \file RunDirectory.cpp
#include "trimps/driver/RunDirectory.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <system_error>

#include "trimps/case/CaseError.hpp"

namespace trimps {

namespace {

namespace fs = std::filesystem;

// The run's files directly in its directory. The .tmp files are the moment of a rename (the index and
// summary.json are written through one), left behind only by a run that was killed there.
const char* const topLevelRunFiles[] = {"particles.xdmf", "particles.xdmf.tmp", "probes.csv",      "sensors.csv",
                                        "steps.csv",      "summary.json",       "summary.json.tmp"};
const char* const previewFiles[] = {"preview.png", "preview.h5", "preview.xdmf", "preview.xdmf.tmp"};

// The snapshot writer's names: snapshot_ and at least six digits (more past 999999 snapshots), then .h5.
bool isSnapshotName(const std::string& name) {
  const std::string prefix = "snapshot_", suffix = ".h5";
  if (name.size() < prefix.size() + 6 + suffix.size()) return false;
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  const auto first = name.begin() + static_cast<long>(prefix.size()),
             last = name.end() - static_cast<long>(suffix.size());
  return std::all_of(first, last, [](char c) { return c >= '0' && c <= '9'; });
}

// Whether path is a regular file or a symbolic link (whatever it points to), without following it.
bool isFileEntry(const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(path, error);
  return !error && (fs::is_regular_file(status) || fs::is_symlink(status));
}

std::vector<std::string> presentFiles(const fs::path& directory, const char* const* names, std::size_t count) {
  std::vector<std::string> found;
  for (std::size_t k = 0; k < count; ++k) {
    if (isFileEntry(directory / names[k])) found.push_back(names[k]);
  }
  return found;
}

// Everything below checkpoints/ is the checkpoint writer's: its file names are its own business.
void appendCheckpointFiles(const fs::path& directory, std::vector<std::string>& found) {
  const fs::path checkpoints = directory / "checkpoints";
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(checkpoints, error))) return;
  for (fs::recursive_directory_iterator it(checkpoints, error), end; !error && it != end; it.increment(error)) {
    if (!it->is_directory(error)) found.push_back(it->path().lexically_relative(directory).generic_string());
  }
}

void appendSnapshotFiles(const fs::path& directory, std::vector<std::string>& found) {
  const fs::path snapshots = directory / "snapshots";
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(snapshots, error))) return;
  for (fs::directory_iterator it(snapshots, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (isSnapshotName(name) && isFileEntry(it->path())) found.push_back("snapshots/" + name);
  }
}

// "a, b, c and 7 more": enough to recognise the run without flooding the terminal.
std::string someOf(const std::vector<std::string>& files) {
  constexpr std::size_t shown = 4;
  std::string text;
  for (std::size_t k = 0; k < files.size() && k < shown; ++k) text += (k ? ", " : "") + files[k];
  if (files.size() > shown) text += " and " + std::to_string(files.size() - shown) + " more";
  return text;
}

// Removes the run's files and the folders of them left empty. Returns what went wrong, or "".
std::string removeRunFiles(const fs::path& directory, const std::vector<std::string>& files) {
  std::error_code error;
  for (const auto& file : files) {
    fs::remove(directory / file, error);
    if (error) return "cannot remove '" + (directory / file).string() + "': " + error.message();
  }
  // Deepest first, so that checkpoints/a/b goes before checkpoints/a; a folder still holding a
  // user's file stays (fs::remove refuses a non-empty directory, and that is no failure here).
  std::vector<fs::path> folders;
  for (const char* top : {"snapshots", "checkpoints"}) {
    const fs::path folder = directory / top;
    if (!fs::is_directory(fs::symlink_status(folder, error))) continue;
    for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
      if (it->is_directory(error) && !it->is_symlink(error)) folders.push_back(it->path());
    }
    folders.push_back(folder);
  }
  std::sort(folders.begin(), folders.end(), [](const fs::path& a, const fs::path& b) {
    return std::distance(a.begin(), a.end()) > std::distance(b.begin(), b.end());
  });
  for (const auto& folder : folders) {
    if (fs::is_empty(folder, error) && !error) fs::remove(folder, error);
  }
  return "";
}

// Rank 0's verdict on the directory ("" when the run may go on), after acting on it in Overwrite mode.
std::string examine(const std::string& directory, RunDirectoryMode mode) {
  const std::vector<std::string> files = listRunFiles(directory);
  const std::string where = "output directory '" + directory + "'";
  switch (mode) {
    case RunDirectoryMode::Fresh:
      if (files.empty()) return "";
      return where + " holds the files of another run (" + someOf(files) +
             "): use --overwrite to replace them, --restart to continue that run, or another --output";
    case RunDirectoryMode::Restart:
      if (!files.empty()) return "";
      return where + " holds no TriMPS run to restart";
    case RunDirectoryMode::Overwrite: {
      const std::string failure = removeRunFiles(directory, files);
      return failure.empty() ? "" : where + ": --overwrite " + failure;
    }
  }
  return "";
}

}  // namespace

std::vector<std::string> listRunFiles(const std::string& directory) {
  const fs::path root(directory);
  std::vector<std::string> found = presentFiles(root, topLevelRunFiles, std::size(topLevelRunFiles));
  appendSnapshotFiles(root, found);
  appendCheckpointFiles(root, found);
  std::sort(found.begin(), found.end());
  return found;
}

std::vector<std::string> listPreviewFiles(const std::string& directory) {
  return presentFiles(fs::path(directory), previewFiles, std::size(previewFiles));
}

void prepareRunDirectory(const std::string& directory, RunDirectoryMode mode, const Teuchos::Comm<int>& comm) {
  std::string failure;
  if (comm.getRank() == 0) {
    try {
      failure = examine(directory, mode);
    } catch (const std::exception& e) {  // a file-system error not reported through an error_code
      failure = "output directory '" + directory + "': " + e.what();
    }
  }
  int length = static_cast<int>(failure.size());
  Teuchos::broadcast(comm, 0, &length);
  failure.resize(static_cast<std::size_t>(length));
  if (length > 0) Teuchos::broadcast(comm, 0, length, failure.data());
  if (!failure.empty()) throw CaseError(failure);
}

}  // namespace trimps
