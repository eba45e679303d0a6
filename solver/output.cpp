#include "output.hpp"
#include "types.hpp"
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace unifsi {

void writeFileAtomically(const std::string& path, const std::string& content) {
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw InputError("cannot write \"" + tmp + "\"");
        out << content;
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw InputError("writing \"" + tmp + "\" failed (disk full?)");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw InputError("cannot rename \"" + tmp + "\" to \"" + path + "\"");
    }
}

void makeDirectories(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError("cannot create directory \"" + dir + "\": " + ec.message());
}

}  // namespace unifsi
