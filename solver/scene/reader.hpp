// The scene reader's tools (the scene room's own; scene.cpp and checks.cpp):
// a JSON object read key by key, each read recorded so that the keys nobody
// asked for are refused (a misspelt key is an error, never ignored), each
// default filled into the resolved scene; values shown in messages.
#pragma once
#include "scene/scene.hpp"
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace unifsi {

// A value as a message shows it: at most 80 characters (a scene may hold a
// huge array), invalid UTF-8 replaced.
inline std::string show(const json& v) {
    std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
    return s.size() <= 80 ? s : s.substr(0, 77) + "...";
}
inline std::string show(double x) {
    if (std::isfinite(x)) return show(json(x));
    return x > 0 ? "infinity" : x < 0 ? "-infinity" : "NaN";  // JSON would print null
}
inline const json& emptyObject() {
    static const json empty = json::object();
    return empty;
}

// Where a string is not valid UTF-8 (RFC 3629), or npos.
size_t invalidUtf8(const std::string& s);
// The nesting depth of a JSON value, without recursion (a value built in
// code, not read by parseJsonText, may be arbitrarily deep).
int depthOf(const json& j, int stopAt);

// A JSON object being read: every read is recorded so that finish() can
// reject the keys nobody asked for (a misspelt key is an error, never ignored).
class Reader {
public:
    Reader(const json& j, std::string path, json& resolved) : j_(j), path_(std::move(path)), out_(resolved) {
        if (!j.is_object()) fail("", "must be an object, got " + show(j));
        out_ = json::object();
    }
    std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
    [[noreturn]] void fail(const std::string& k, const std::string& why) const {
        std::string where = k.empty() ? (path_.empty() ? "(top level)" : path_) : key(k);
        throw InputError("scene: " + where + ": " + why);
    }
    bool has(const std::string& k) const { return j_.contains(k); }
    const json& raw(const std::string& k) {
        used_.insert(k);
        if (!j_.contains(k)) fail(k, "is required");
        return j_.at(k);
    }
    double number(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_number()) fail(k, "must be a number, got " + show(v));
        double x = v.get<double>();
        if (!std::isfinite(x)) fail(k, "must be finite");
        out_[k] = x;
        return x;
    }
    double number(const std::string& k, double def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return number(k);
    }
    // An integer in [lo, hi], checked before any conversion (a JSON integer
    // may exceed every C++ type: it must be refused, not wrapped).
    long integer(const std::string& k, long lo, long hi) {
        const json& v = raw(k);
        if (!v.is_number_integer()) fail(k, "must be an integer, got " + show(v));
        const bool inRange = v.is_number_unsigned()
                                 ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
                                       static_cast<std::int64_t>(v.get<std::uint64_t>()) >= lo
                                 : v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
        if (!inRange) fail(k, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + show(v));
        long x = static_cast<long>(v.get<std::int64_t>());
        out_[k] = x;
        return x;
    }
    long integer(const std::string& k, long lo, long hi, long def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return integer(k, lo, hi);
    }
    bool boolean(const std::string& k, bool def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        const json& v = raw(k);
        if (!v.is_boolean()) fail(k, "must be true or false, got " + show(v));
        out_[k] = v;
        return v.get<bool>();
    }
    std::string string(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_string()) fail(k, "must be a string, got " + show(v));
        const std::string& s = v.get_ref<const std::string&>();
        if (invalidUtf8(s) != std::string::npos) fail(k, "is not valid UTF-8 text");
        out_[k] = v;
        return s;
    }
    std::string string(const std::string& k, const std::string& def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return string(k);
    }
    std::string choice(const std::string& k, const std::vector<std::string>& options) {
        std::string s = string(k);
        for (const auto& o : options)
            if (s == o) return s;
        fail(k, "must be one of " + list(options) + ", got " + show(json(s)));
    }
    std::string choice(const std::string& k, const std::vector<std::string>& options, const std::string& def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return choice(k, options);
    }
    Vec2 vec2(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            fail(k, "must be an array of two numbers, got " + show(v));
        Vec2 x(v[0].get<double>(), v[1].get<double>());
        if (!x.allFinite()) fail(k, "must be finite");
        out_[k] = {x.x(), x.y()};
        return x;
    }
    Vec2 vec2(const std::string& k, const Vec2& def) {
        if (!has(k)) { used_.insert(k); out_[k] = {def.x(), def.y()}; return def; }
        return vec2(k);
    }
    Reader object(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_object()) fail(k, "must be an object, got " + show(v));
        return Reader(v, key(k), out_[k]);
    }
    // An optional section: an empty one when absent (its defaults are filled).
    Reader section(const std::string& k) {
        if (has(k)) return object(k);
        used_.insert(k);
        return Reader(emptyObject(), key(k), out_[k]);
    }
    void finish() const {
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!used_.count(it.key())) fail(it.key(), "unknown key");
    }
    static std::string list(const std::vector<std::string>& o) {
        std::string s;
        for (size_t i = 0; i < o.size(); ++i) s += (i ? ", \"" : "\"") + o[i] + "\"";
        return s;
    }
    json& out() { return out_; }
    void markUsed(const std::string& k) { used_.insert(k); }
    // An optional array of at most `most` objects (empty when absent): each
    // item read by each(reader, index), then checked for unknown keys.
    template <class Each>
    void objects(const std::string& k, const std::string& what, size_t most, Each each) {
        out_[k] = json::array();
        if (!has(k)) return markUsed(k);
        const json& list = raw(k);
        if (!list.is_array()) fail(k, "must be an array of " + what + " objects");
        if (list.size() > most) fail(k, "at most " + std::to_string(most) + " " + k + " (got " + std::to_string(list.size()) + ")");
        for (size_t i = 0; i < list.size(); ++i) {
            json one;
            Reader r(list[i], key(k) + "[" + std::to_string(i) + "]", one);
            each(r, i);
            r.finish();
            out_[k].push_back(one);
        }
    }

private:
    const json& j_;
    std::string path_;
    json& out_;
    std::set<std::string> used_;
};

inline void positive(Reader& r, const std::string& k, double x) {
    if (!(x > 0)) r.fail(k, "must be > 0 (got " + show(x) + ")");
}
// A length in metres: the geometry is computed in double precision, and a
// value outside [1e-9, 1e9] m loses the cells' size in round-off or overflows
// their areas.
inline void length(Reader& r, const std::string& k, double x) {
    positive(r, k, x);
    if (x < 1e-9 || x > 1e9) r.fail(k, "must be in [1e-9, 1e9] m (got " + show(x) + ")");
}

}  // namespace unifsi
