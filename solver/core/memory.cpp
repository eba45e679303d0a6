#include "core/memory.hpp"
#include <cmath>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace unifsi {

double physicalMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? double(pages) * double(size) : 4.0 * 1073741824.0;
}

double defaultMemoryLimitBytes() { return 0.5 * physicalMemoryBytes(); }

double residentBytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmRSS:", 0) == 0) return 1024.0 * std::stod(line.substr(6));  // kB
    return peakResidentBytes();
}

double peakResidentBytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::stod(line.substr(6));  // kB
    struct rusage ru;
    if (::getrusage(RUSAGE_SELF, &ru) != 0) return std::nan("");
#ifdef __APPLE__
    return double(ru.ru_maxrss);  // bytes on macOS
#else
    return 1024.0 * double(ru.ru_maxrss);
#endif
}

}  // namespace unifsi
