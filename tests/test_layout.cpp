// The layout of solver/ (issue 41): one folder ("room") per concern, each
// with a README whose line "May include: ..." names the rooms its sources may
// include.  Checked here: every solver source sits in a room, every include
// of a solver header names its room and is allowed by the README, and the
// allowed relation has no cycle (the include graph points one way).  And the
// studies' cache key (studies/source_hash.sh) moves with a change in any
// room but plot/, and in analytic/.
#include "catch.hpp"
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::string slurpFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// room -> the rooms its README allows.
std::map<std::string, std::set<std::string>> allowedIncludes(const fs::path& solver) {
    std::map<std::string, std::set<std::string>> allowed;
    for (const auto& e : fs::directory_iterator(solver)) {
        if (!e.is_directory()) continue;
        const std::string room = e.path().filename().string();
        const std::string text = slurpFile(e.path() / "README.md");
        INFO("solver/" << room << "/README.md");
        const auto at = text.find("May include:");
        REQUIRE(at != std::string::npos);
        std::string list = text.substr(at + 12, text.find('\n', at) - at - 12);
        std::set<std::string>& rooms = allowed[room];
        std::regex word("[a-z_]+");
        if (list.find("nothing") == std::string::npos)
            for (std::sregex_iterator w(list.begin(), list.end(), word), end; w != end; ++w) rooms.insert(w->str());
    }
    return allowed;
}

std::string sourceHash(const fs::path& root) {
    const std::string cmd = "sh '" + (fs::path("..") / "studies" / "source_hash.sh").string() + "' '" + root.string() + "'";
    FILE* p = popen(cmd.c_str(), "r");
    REQUIRE(p != nullptr);
    char buf[64] = {0};
    const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
    REQUIRE(pclose(p) == 0);
    REQUIRE(got);
    return std::string(buf);
}

}  // namespace

TEST_CASE("solver/: every source in a room, every include allowed by its room's README, no cycle", "[layout]") {
    const fs::path solver = fs::path("..") / "solver";
    const auto allowed = allowedIncludes(solver);
    REQUIRE(allowed.size() >= 10);
    for (const auto& [room, rooms] : allowed)
        for (const std::string& r : rooms) {
            INFO("solver/" << room << "/README.md allows " << r);
            CHECK(allowed.count(r) == 1);
        }
    // The headers of solver/, by file name -> room.
    std::map<std::string, std::string> roomOf;
    int sources = 0;
    for (const auto& e : fs::recursive_directory_iterator(solver)) {
        const std::string ext = e.path().extension().string();
        if (ext != ".cpp" && ext != ".hpp") continue;
        ++sources;
        INFO(e.path().string());
        CHECK(e.path().parent_path().parent_path() == solver);  // one level: solver/<room>/<file>
        if (ext == ".hpp") roomOf[e.path().filename().string()] = e.path().parent_path().filename().string();
    }
    REQUIRE(sources > 60);
    const std::regex include("#include \"([^\"]+)\"");
    for (const auto& e : fs::recursive_directory_iterator(solver)) {
        const std::string ext = e.path().extension().string();
        if (ext != ".cpp" && ext != ".hpp") continue;
        const std::string room = e.path().parent_path().filename().string();
        const std::string text = slurpFile(e.path());
        for (std::sregex_iterator m(text.begin(), text.end(), include), end; m != end; ++m) {
            const std::string target = (*m)[1].str();
            INFO(e.path().string() << " includes \"" << target << "\"");
            const auto slash = target.find('/');
            if (slash == std::string::npos) {
                // Only analytic/'s headers are named bare (-Ianalytic).
                CHECK(roomOf.count(target) == 0);
                CHECK(fs::exists(fs::path("..") / "analytic" / target));
                continue;
            }
            const std::string to = target.substr(0, slash);
            REQUIRE(allowed.count(to) == 1);
            CHECK(fs::exists(solver / target));
            if (to != room) CHECK(allowed.at(room).count(to) == 1);
        }
    }
    // No cycle among the allowed rooms: a depth-first search finds no back edge.
    std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
    std::function<bool(const std::string&)> acyclic = [&](const std::string& r) {
        state[r] = 1;
        for (const std::string& to : allowed.at(r)) {
            if (state[to] == 1) return false;
            if (state[to] == 0 && !acyclic(to)) return false;
        }
        state[r] = 2;
        return true;
    };
    for (const auto& [room, rooms] : allowed) {
        INFO("a cycle through solver/" << room);
        if (state[room] == 0) CHECK(acyclic(room));
    }
}

TEST_CASE("the studies' cache key moves with a change in any room but plot/, and in analytic/", "[layout]") {
    const fs::path tmp = fs::temp_directory_path() / ("unifsi-layout-" + std::to_string(::getpid()));
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    fs::copy(fs::path("..") / "solver", tmp / "solver", fs::copy_options::recursive);
    fs::copy(fs::path("..") / "analytic", tmp / "analytic", fs::copy_options::recursive);
    const std::string base = sourceHash(tmp);
    REQUIRE(base.size() >= 16);
    CHECK(base == sourceHash(fs::path("..")));  // the copy hashes as the tree
    std::vector<fs::path> rooms{tmp / "analytic"};
    for (const auto& e : fs::directory_iterator(tmp / "solver"))
        if (e.is_directory()) rooms.push_back(e.path());
    REQUIRE(rooms.size() >= 11);
    for (const fs::path& room : rooms) {
        fs::path source;
        for (const auto& e : fs::directory_iterator(room))
            if (e.path().extension() == ".cpp" || e.path().extension() == ".hpp") source = e.path();
        INFO(source.string());
        REQUIRE(!source.empty());
        const std::string before = slurpFile(source);
        std::ofstream(source, std::ios::app) << "\n// changed\n";
        const bool plot = room.filename() == "plot";
        CHECK((sourceHash(tmp) == base) == plot);
        std::ofstream(source, std::ios::binary | std::ios::trunc) << before;
        CHECK(sourceHash(tmp) == base);
    }
    // A new file in a room counts too.
    std::ofstream(tmp / "solver" / "core" / "new.hpp") << "// new\n";
    CHECK(sourceHash(tmp) != base);
    fs::remove_all(tmp);
}
