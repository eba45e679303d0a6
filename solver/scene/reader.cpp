#include "scene/reader.hpp"
#include <unordered_set>

namespace unifsi {

// Where a string is not valid UTF-8 (RFC 3629), or npos.
size_t invalidUtf8(const std::string& s) {
    size_t i = 0;
    while (i < s.size()) {
        const unsigned char c = s[i];
        int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
        if (n < 0 || (n == 1 && c < 0xC2) || (n == 3 && c > 0xF4)) return i;
        if (n > 0 && i + n >= s.size()) return i;
        unsigned cp = n == 0 ? c : c & (0x3F >> n);
        for (int k = 1; k <= n; ++k) {
            const unsigned char d = s[i + k];
            if ((d >> 6) != 0x2) return i;
            cp = (cp << 6) | (d & 0x3F);
        }
        if ((n == 2 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (n == 3 && (cp < 0x10000 || cp > 0x10FFFF)))
            return i;
        i += n + 1;
    }
    return std::string::npos;
}

// The nesting depth of a JSON value, without recursion (a value built in
// code, not read by parseJsonText, may be arbitrarily deep).
int depthOf(const json& j, int stopAt) {
    std::vector<std::pair<const json*, int>> stack{{&j, 1}};
    int deepest = 0;
    while (!stack.empty()) {
        auto [v, d] = stack.back();
        stack.pop_back();
        deepest = std::max(deepest, d);
        if (deepest > stopAt) return deepest;
        if (v->is_structured())
            for (const auto& c : *v) stack.push_back({&c, d + 1});
    }
    return deepest;
}

namespace {

// The JSON text reader's checks, applied as the parser builds the tree.
struct ParseGuard {
    std::string what;
    std::vector<std::unordered_set<std::string>> keys;  // per open object
    bool operator()(int depth, json::parse_event_t event, json& parsed) {
        using E = json::parse_event_t;
        if ((event == E::object_start || event == E::array_start) && depth >= kMaxDepth)
            throw InputError(what + ": nested more than " + std::to_string(kMaxDepth) + " levels deep");
        if (event == E::object_start) keys.emplace_back();
        if (event == E::object_end && !keys.empty()) keys.pop_back();
        if (event == E::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
            throw InputError(what + ": the key " + show(parsed) + " appears twice in one object");
        return true;
    }
};

}  // namespace

json parseJsonText(const std::string& text, const std::string& what) {
    try {
        ParseGuard guard{what, {}};
        return json::parse(text, std::ref(guard));
    } catch (const json::exception& e) {
        std::string m = e.what();
        if (m.size() > 300) m = m.substr(0, 300) + "...";
        // nlohmann's messages are ASCII but quote the offending bytes: keep them printable.
        for (char& ch : m)
            if (static_cast<unsigned char>(ch) >= 0x80 || static_cast<unsigned char>(ch) < 0x20) ch = '?';
        throw InputError(what + " is not valid JSON: " + m);
    }
}

void applyOverride(json& j, const std::string& a) {
    const std::string shown = a.size() > 80 ? a.substr(0, 77) + "..." : a;
    size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set " + shown + ": expected dotted.key=value");
    std::string path = a.substr(0, eq), text = a.substr(eq + 1);
    if (invalidUtf8(a) != std::string::npos) throw InputError("--set: the assignment is not valid UTF-8 text");
    json value;
    // JSON if it parses as JSON, else a bare word taken as a string.
    const bool looksJson = !text.empty() && (std::string("{[\"-0123456789").find(text[0]) != std::string::npos ||
                                             text == "true" || text == "false" || text == "null");
    if (looksJson) value = parseJsonText(text, "--set " + path);
    else value = text;
    std::vector<std::string> parts;
    size_t start = 0;
    while (true) {  // every part, the empty ones too ("mesh." and "a..b" are errors)
        size_t dot = path.find('.', start);
        parts.push_back(path.substr(start, dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    if (parts.size() > static_cast<size_t>(kMaxDepth)) throw InputError("--set " + shown + ": the key is nested too deep");
    json* node = &j;
    for (size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].empty()) throw InputError("--set " + shown + ": empty key in \"" + path + "\"");
        if (node->is_null()) *node = json::object();  // a new section
        if (!node->is_object()) throw InputError("--set " + shown + ": \"" + parts[i - 1] + "\" is not an object");
        // key[n]...: an element of an existing array (probes[0].name).
        std::string key = parts[i];
        std::vector<long> index;
        while (!key.empty() && key.back() == ']') {
            const size_t open = key.rfind('[');
            const std::string n = open == std::string::npos ? "" : key.substr(open + 1, key.size() - open - 2);
            if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos)
                throw InputError("--set " + shown + ": \"" + parts[i] + "\": an array element is key[n], n a whole number");
            index.insert(index.begin(), std::stol(n));
            key = key.substr(0, open);
        }
        if (key.empty()) throw InputError("--set " + shown + ": empty key in \"" + path + "\"");
        if (index.empty()) {
            if (i + 1 == parts.size()) (*node)[key] = value;
            else node = &(*node)[key];
            continue;
        }
        node = &(*node)[key];
        std::string at = key;
        for (long n : index) {
            if (!node->is_array()) throw InputError("--set " + shown + ": \"" + at + "\" is not an array");
            if (n >= static_cast<long>(node->size()))
                throw InputError("--set " + shown + ": \"" + at + "\" has " + std::to_string(node->size()) +
                                 " elements (from 0): no element " + std::to_string(n));
            node = &(*node)[static_cast<size_t>(n)];
            at += "[" + std::to_string(n) + "]";
        }
        if (i + 1 == parts.size()) *node = value;
    }
}

}  // namespace unifsi
