#include "io/output.hpp"
#include <sstream>
#include <fstream>
#include <cstdint>
#include "core/types.hpp"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <unistd.h>

namespace unifsi {

namespace {
std::string reason() { return std::strerror(errno); }

// Everything to the fd, retrying short writes; false on an error (ENOSPC...).
bool writeAll(int fd, const std::string& s) {
    const char* p = s.data();
    size_t left = s.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        left -= static_cast<size_t>(n);
    }
    return true;
}

// "<name>.tmp<digits>": what writeFileAtomically leaves when its process is killed.
bool isTemporary(const std::string& name) {
    const size_t at = name.rfind(".tmp");
    if (at == std::string::npos || at + 4 == name.size()) return false;
    for (size_t i = at + 4; i < name.size(); ++i)
        if (name[i] < '0' || name[i] > '9') return false;
    return true;
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw IoError("cannot write \"" + tmp + "\": " + reason());
    const bool ok = writeAll(fd, content);
    const std::string why = ok ? "" : reason();
    if (::close(fd) != 0 || !ok) {
        std::remove(tmp.c_str());
        throw IoError("writing \"" + path + "\" failed: " + (ok ? reason() : why) + " (the file is not written)");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string r = reason();
        std::remove(tmp.c_str());
        throw IoError("cannot rename \"" + tmp + "\" to \"" + path + "\": " + r);
    }
}

std::string fileChecksum(const std::string& content) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : content) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char b[24];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
}

std::string checkResultFiles(const std::string& dir, const std::map<std::string, FileRecord>& recorded) {
    for (const auto& [name, rec] : recorded) {
        const std::string path = dir + "/" + name;
        std::ifstream in(path, std::ios::binary);
        if (!in) return path + " is missing (summary.json records it)";
        std::ostringstream s;
        s << in.rdbuf();
        const std::string text = s.str();
        if (text.size() != rec.bytes)
            return path + " has " + std::to_string(text.size()) + " bytes, summary.json records " + std::to_string(rec.bytes) +
                   " (torn or edited)";
        if (fileChecksum(text) != rec.checksum) return path + " differs from the checksum summary.json records (edited)";
    }
    return "";
}

void makeDirectories(const std::string& dir) {
    if (dir.empty()) throw IoError("an empty directory name");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw IoError("cannot create directory \"" + dir + "\": " + ec.message());
    if (!std::filesystem::is_directory(dir, ec)) throw IoError("\"" + dir + "\" is not a directory");
}

ResultDir::ResultDir(const std::string& dir) : dir_(dir) {
    makeDirectories(dir_);
    const std::string lock = dir_ + "/.unifsi.lock";
    lockFd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lockFd_ < 0) throw IoError("cannot write into \"" + dir_ + "\": " + reason());
    if (::flock(lockFd_, LOCK_EX | LOCK_NB) != 0) {
        const bool busy = errno == EWOULDBLOCK;
        const std::string r = reason();
        ::close(lockFd_);
        lockFd_ = -1;
        throw IoError(busy ? "\"" + dir_ + "\" is in use by another run (give this one another --out)"
                           : "cannot lock \"" + lock + "\": " + r);
    }
    // Holding the lock, every temporary file here is a killed run's.
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir_, ec))
        if (isTemporary(e.path().filename().string())) std::filesystem::remove(e.path(), ec);
    for (const char* f : kResultFiles) {
        const std::string p = dir_ + "/" + f;
        if (std::remove(p.c_str()) != 0 && errno != ENOENT)
            throw IoError("cannot remove the previous result \"" + p + "\": " + reason());
    }
    // The previous frames (the .vts files of fields/) and the previous run's
    // pictures (`unifsi plot`'s .png, .svg and .gif in plots/: they would
    // show another scene), with their temporaries; only those.
    auto clear = [&](const std::string& sub, std::initializer_list<const char*> endings) {
        const std::string d = dir_ + "/" + sub;
        if (!std::filesystem::is_directory(d, ec)) return;
        for (const auto& e : std::filesystem::directory_iterator(d, ec)) {
            const std::string name = e.path().filename().string();
            bool ours = isTemporary(name);
            for (const char* x : endings) {
                const size_t n = std::strlen(x);
                ours = ours || (name.size() > n && name.compare(name.size() - n, n, x) == 0);
            }
            if (ours && !std::filesystem::remove(e.path(), ec) && ec)
                throw IoError("cannot remove the previous result \"" + e.path().string() + "\": " + ec.message());
        }
    };
    clear("fields", {".vts"});
    clear("plots", {".png", ".svg", ".gif"});
}

ResultDir::~ResultDir() {
    if (lockFd_ >= 0) ::close(lockFd_);  // releases the lock
}

std::map<std::string, FileRecord> recordedFiles(const nlohmann::json& summary) {
    std::map<std::string, FileRecord> m;
    if (!summary.contains("files") || !summary["files"].is_object()) return m;
    for (const auto& [name, v] : summary["files"].items())
        if (v.is_object() && v.contains("bytes") && v.contains("fnv1a64") && v["bytes"].is_number_unsigned() && v["fnv1a64"].is_string())
            m[name] = {v["bytes"].get<std::size_t>(), v["fnv1a64"].get<std::string>()};
        else
            m[name] = {static_cast<std::size_t>(-1), "unreadable"};  // fails the check, named
    return m;
}

std::string checkRunFiles(const std::string& dir, const nlohmann::json& summary) {
    if (!summary.contains("checksum") || !summary.contains("files")) return "summary.json records no checksums";
    nlohmann::json rest = summary;
    rest.erase("checksum");
    if (!summary["checksum"].is_string() || summary["checksum"].get<std::string>() != fileChecksum(rest.dump()))
        return dir + "/summary.json differs from its own checksum (edited)";
    return checkResultFiles(dir, recordedFiles(summary));
}

}  // namespace unifsi
