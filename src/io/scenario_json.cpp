// The JSON layer under the scenario reader (see scenario_json.h).
#include "scenario_json.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "arches/scenario.h"

namespace arches::detail {

using nlohmann::json;

namespace {

// Appends the compact serialization of `v` (what v.dump() gives) to `out`, stopping
// once `out` is longer than `limit`: a bad value may be megabytes long or nested
// deeply (an in-process caller's JSON has no depth limit), and only its first
// characters are shown. Each level appends at least one character, so the recursion
// is at most `limit` deep.
void append_preview(const json& v, std::string& out, size_t limit) {
    if (out.size() > limit) return;
    if (v.is_array() || v.is_object()) {
        const bool object = v.is_object();
        out += object ? '{' : '[';
        for (auto it = v.begin(); it != v.end() && out.size() <= limit; ++it) {
            if (it != v.begin()) out += ',';
            if (object) {
                append_preview(json(it.key()), out, limit);
                out += ':';
            }
            append_preview(*it, out, limit);
        }
        out += object ? '}' : ']';
    } else if (v.is_string()) {
        // Only the first limit + 1 bytes can be shown; cut there, on a UTF-8 boundary.
        const std::string& text = v.get_ref<const std::string&>();
        size_t cut = std::min(text.size(), limit + 1);
        while (cut < text.size() && cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
        out += json(text.substr(0, cut)).dump(-1, ' ', false, json::error_handler_t::replace);
    } else {
        out += v.dump();
    }
}

// "0x00", or "0x67 'g'" for a printable byte.
std::string byte_text(unsigned char c) {
    char buf[16];
    if (c > 0x20 && c < 0x7f)
        std::snprintf(buf, sizeof buf, "0x%02x '%c'", c, c);
    else
        std::snprintf(buf, sizeof buf, "0x%02x", c);
    return buf;
}

// The offset just past the top-level value of `text`, which the parser has accepted
// as one complete JSON value (so brackets balance and strings close).
size_t end_of_value(const std::string& text) {
    size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // the parser skips a UTF-8 byte order mark
    i = text.find_first_not_of(" \t\n\r", i);
    if (i == std::string::npos) return text.size();
    const char first = text[i];
    if (first == '{' || first == '[' || first == '"') {
        int depth = 0;
        for (bool in_string = false; i < text.size(); ++i) {
            const char c = text[i];
            if (in_string) {
                if (c == '\\') ++i;
                else if (c == '"') in_string = false;
            } else if (c == '"') {
                in_string = true;
            } else if (c == '{' || c == '[') {
                ++depth;
            } else if (c == '}' || c == ']') {
                --depth;
            }
            if (!in_string && depth == 0) return i + 1;
        }
        return text.size();
    }
    // A number or a literal.
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '.' ||
                               text[i] == '+' || text[i] == '-'))
        ++i;
    return i;
}

// Builds the DOM of one JSON text as json::parse does, and enforces the parsing
// limits as it goes, naming the JSON pointer of the offending value. It never
// recurses (nor does nlohmann's parser); nesting is bounded before a value deeper
// than kMaxDepth exists, so nothing downstream (dump, copies, comparisons) recurses
// deeply either. `base` and `base_depth` place the text inside a document (a --set
// value at its key).
class LimitedReader final : public json::json_sax_t {
public:
    LimitedReader(const std::string& source, const std::string& base, int base_depth)
        : source_(source), pointer_(base), depth_(base_depth) {}

    json take() { return std::move(root_); }

    bool null() override { return put(nullptr); }
    bool boolean(bool b) override { return put(b); }
    bool number_integer(number_integer_t x) override { return put(x); }
    bool number_unsigned(number_unsigned_t x) override { return put(x); }
    bool number_float(number_float_t x, const string_t& text) override {
        // A number too large is reported by the parser (parse_error below); one too
        // small for a double would silently become 0.
        if (x == 0.0 && text.find_first_of("123456789") < text.find_first_of("eE"))
            throw ScenarioError(source_, child_pointer(),
                                shortened(text) + " is outside the range of a double (it is not 0 but would be read as 0)");
        return put(x);
    }
    bool string(string_t& s) override { return put(std::move(s)); }
    bool binary(binary_t& b) override { return put(json::binary(std::move(b))); }  // not in JSON text
    bool start_object(std::size_t) override { return open(json::object()); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& k) override {
        if (k.size() > kMaxKeyBytes)
            throw ScenarioError(source_, pointer_,
                                "a key of " + std::to_string(k.size()) + " bytes (" + json(shortened(k, 40)).dump() +
                                    "): expected at most " + std::to_string(kMaxKeyBytes) + " bytes");
        key_ = std::move(k);
        if (stack_.back()->contains(key_))
            throw ScenarioError(source_, child_pointer(),
                                "duplicate key: the object already has " + json(key_).dump() +
                                    " (only one of the two values could be used)");
        return true;
    }
    bool parse_error(std::size_t, const std::string& token, const json::exception& e) override {
        if (e.id == 406)  // number overflow
            throw ScenarioError(source_, child_pointer(), shortened(token) + " is outside the range of a double");
        // The parser quotes the token it stopped at, which may be a whole long string.
        std::string what = e.what();
        const std::string quoted = "last read: '" + token + "'";
        const size_t at = what.find(quoted);
        if (at != std::string::npos && token.size() > 60)
            what.replace(at, quoted.size(), "last read: '" + shortened(token) + "'");
        throw MalformedJson(what);
    }

private:
    // The pointer of the value the parser reads next.
    std::string child_pointer() const {
        if (stack_.empty()) return pointer_;
        const json& top = *stack_.back();
        return pointer_ + "/" + (top.is_array() ? std::to_string(top.size()) : escape_pointer_token(key_));
    }
    json* place(json&& v) {
        if (stack_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        json& top = *stack_.back();
        if (top.is_array()) {
            top.push_back(std::move(v));
            return &top.back();
        }
        json& slot = top[key_];
        slot = std::move(v);
        return &slot;
    }
    bool put(json&& v) {
        place(std::move(v));
        return true;
    }
    bool open(json&& container) {
        const std::string ptr = child_pointer();
        if (depth_ + 1 > kMaxDepth)
            throw ScenarioError(source_, ptr,
                                "arrays and objects nested deeper than " + std::to_string(kMaxDepth) +
                                    " levels: expected at most " + std::to_string(kMaxDepth) + " (a scenario needs 3)");
        stack_.push_back(place(std::move(container)));
        cut_.push_back(pointer_.size());
        pointer_ = ptr;
        ++depth_;
        return true;
    }
    bool close() {
        stack_.pop_back();
        pointer_.resize(cut_.back());
        cut_.pop_back();
        --depth_;
        return true;
    }

    const std::string& source_;
    std::string pointer_;        // of the innermost open array or object
    int depth_;                  // arrays and objects open, the base included
    std::vector<json*> stack_;   // the open arrays and objects, innermost last
    std::vector<size_t> cut_;    // pointer_.size() before each was opened
    std::string key_;            // the member being read in the innermost object
    json root_;
};

}  // namespace

std::string describe(const json& v) {
    std::string s;
    append_preview(v, s, 60);
    if (s.size() > 60) {
        size_t cut = 57;  // not inside a UTF-8 sequence
        while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
        s = s.substr(0, cut) + "...";
    }
    return s;
}

std::string type_name(const json& v) {
    if (v.is_number_integer() || v.is_number_unsigned()) return "an integer";
    if (v.is_number()) return "a number";
    if (v.is_array() || v.is_object()) return std::string("an ") + v.type_name();
    return std::string("a ") + v.type_name();
}

// `text` shortened to about `keep` bytes for a message (the middle replaced by "...").
std::string shortened(const std::string& text, size_t keep) {
    if (text.size() <= keep) return text;
    size_t head = keep - 20, tail = text.size() - 17;  // cut between UTF-8 sequences
    auto continuation = [&](size_t i) { return (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80; };
    while (head > 0 && continuation(head)) --head;
    while (tail < text.size() && continuation(tail)) ++tail;
    return text.substr(0, head) + "..." + text.substr(tail);
}

// RFC 6901: "~" -> "~0", "/" -> "~1".
std::string escape_pointer_token(const std::string& key) {
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : (c == '/' ? "~1" : std::string(1, c));
    return out;
}

// Parses one JSON text within the limits; throws ScenarioError (a limit) or
// MalformedJson (not JSON).
json read_json(const std::string& text, const std::string& source, const std::string& base, int base_depth) {
    LimitedReader reader(source, base, base_depth);
    // Not strict: the parser stops after the value, and the test below finds any
    // bytes after it. (Strict parsing treats a NUL byte as the end of the input.)
    json::sax_parse(text, &reader, json::input_format_t::json, false);
    const size_t end = end_of_value(text);
    const size_t extra = text.find_first_not_of(" \t\n\r", end);
    if (extra != std::string::npos)
        throw MalformedJson(std::to_string(text.size() - extra) + " byte(s) after the end of the document, from byte offset " +
                            std::to_string(extra) + " (" + byte_text(static_cast<unsigned char>(text[extra])) +
                            "): expected nothing but whitespace after the top-level value (bytes 0 to " +
                            std::to_string(end - 1) + ")");
    return reader.take();
}

// The whole file, at most kMaxFileBytes, read before parsing (so the checks do not
// depend on how a stream delivers bytes, and /dev/zero is refused, not read for ever).
std::string read_scenario_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    if (!in) throw ScenarioError(path, "", "cannot open the scenario file");
    if (std::filesystem::is_directory(path, ec))
        throw ScenarioError(path, "", "cannot read the scenario file: it is a directory");
    std::string text;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<size_t>(in.gcount()));
        if (text.size() > kMaxFileBytes) {
            // The size if it is known (not for a pipe or /dev/zero): nothing more is read.
            std::string size = "more than " + std::to_string(kMaxFileBytes);
            const auto bytes = std::filesystem::file_size(path, ec);
            if (!ec && bytes > kMaxFileBytes) size = std::to_string(bytes);
            throw ScenarioError(path, "",
                                "the file is " + size + " bytes long: expected a scenario file of at most " +
                                    std::to_string(kMaxFileBytes) + " bytes (1 MiB)");
        }
    }
    if (in.bad()) throw ScenarioError(path, "", "cannot read the scenario file");
    return text;
}

}  // namespace arches::detail
