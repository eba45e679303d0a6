// Result files are written whole or not at all: to a temporary file beside
// the target, then renamed over it.  A run's directory holds one run's
// result set only (ResultDir).  Failures are IoError (exit status 3).
#pragma once
#include <cstddef>
#include <map>
#include <string>
#include <nlohmann/json.hpp>

namespace unifsi {

void writeFileAtomically(const std::string& path, const std::string& content);

// A file's checksum as summary.json records it: FNV-1a, 64 bits, in hex.  It
// finds a torn, truncated or edited result file (any changed byte), not a
// forger who rewrites summary.json too.
std::string fileChecksum(const std::string& content);
struct FileRecord {
    std::size_t bytes = 0;
    std::string checksum;
};
// Empty if every file of `recorded` (names relative to dir) has its size and
// checksum; else which file does not, and how.
std::string checkResultFiles(const std::string& dir, const std::map<std::string, FileRecord>& recorded);
void makeDirectories(const std::string& dir);
// summary.json's "files": each result file's recorded size and checksum
// (empty for a summary that records none: made before they were recorded).
std::map<std::string, FileRecord> recordedFiles(const nlohmann::json& summary);
// Empty if summary.json matches its own checksum and every file it records
// its size and checksum; else why not, the file named ("summary.json records
// no checksums" for one made before they were recorded).
std::string checkRunFiles(const std::string& dir, const nlohmann::json& summary);

// The files a run writes into its directory, summary.json last: its presence
// means the others are whole and of the same run.
// The VTK frames (fields.pvd and fields/*.vts) belong to the set too.
inline constexpr const char* kResultFiles[] = {"summary.json", "cache-key", "probes.csv", "fields.csv", "fields.pvd"};

// A run's output directory, held while the run lasts.  Opening it creates the
// directory if missing, takes an exclusive lock (a second run into the same
// directory is refused at once, not interleaved), removes the temporary files
// a killed run left there, and removes the previous result set -- summary.json
// first -- before anything new is written.  So a run killed at any moment
// leaves either no summary.json, or a whole result set of one run; and an
// unwritable directory is found before the run, not after it.
class ResultDir {
public:
    explicit ResultDir(const std::string& dir);
    ~ResultDir();
    ResultDir(const ResultDir&) = delete;
    ResultDir& operator=(const ResultDir&) = delete;
    const std::string& path() const { return dir_; }
    // Each file written is recorded (its last content's size and checksum)
    // for summary.json's "files".
    void write(const std::string& name, const std::string& content) const {
        writeFileAtomically(dir_ + "/" + name, content);
        written_[name] = {content.size(), fileChecksum(content)};
    }
    const std::map<std::string, FileRecord>& written() const { return written_; }

private:
    std::string dir_;
    mutable std::map<std::string, FileRecord> written_;
    int lockFd_ = -1;
};

}  // namespace unifsi
