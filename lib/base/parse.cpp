// SPDX-License-Identifier: MIT
#include "base/parse.hpp"

#include <cstdio>
#include <cstring>
#include <string>

#include "base/error.hpp"

namespace rsr {

const char *check_dimensions(long long width, long long height) {
    if (width <= 0 || height <= 0) return "must be positive";
    if (width > RSR_MAX_SIDE || height > RSR_MAX_SIDE) return "exceeds RSR_MAX_SIDE (65536)";
    if (width * height > RSR_MAX_CELLS) return "width * height exceeds RSR_MAX_CELLS (2^28)";
    return nullptr;
}

namespace {

// Splits the text into lines, accepting \n and \r\n, and tracks numbers.
class LineReader {
public:
    LineReader(const char *text, size_t length) : p_(text), end_(text + length) {}
    bool next(const char **line, size_t *len) {
        if (p_ >= end_) return false;
        const char *nl = static_cast<const char *>(std::memchr(p_, '\n', size_t(end_ - p_)));
        const char *stop = nl ? nl : end_;
        *line = p_;
        *len = size_t(stop - p_);
        if (*len > 0 && (*line)[*len - 1] == '\r') --*len;
        p_ = nl ? nl + 1 : end_;
        ++number_;
        return true;
    }
    int number() const { return number_; }
    size_t remaining() const { return size_t(end_ - p_); }

private:
    const char *p_;
    const char *end_;
    int number_ = 0;
};

bool is_space(char c) { return c == ' ' || c == '\t'; }

// "key value" header line: returns the key and points *value at the rest.
std::string header_key(const char *line, size_t len, const char **value, size_t *vlen) {
    size_t i = 0;
    while (i < len && is_space(line[i])) ++i;
    size_t k = i;
    while (i < len && !is_space(line[i])) ++i;
    std::string key(line + k, i - k);
    while (i < len && is_space(line[i])) ++i;
    size_t e = len;
    while (e > i && is_space(line[e - 1])) --e;
    *value = line + i;
    *vlen = e - i;
    return key;
}

bool parse_int(const char *s, size_t len, long long *out) {
    if (len == 0 || len > 12) return false;
    long long v = 0;
    size_t i = 0;
    bool neg = false;
    if (s[0] == '-' || s[0] == '+') {
        neg = s[0] == '-';
        i = 1;
        if (len == 1) return false;
    }
    for (; i < len; ++i) {
        if (s[i] < '0' || s[i] > '9') return false;
        v = v * 10 + (s[i] - '0');
    }
    *out = neg ? -v : v;
    return true;
}

bool blank(const char *line, size_t len) {
    for (size_t i = 0; i < len; ++i)
        if (!is_space(line[i])) return false;
    return true;
}

// Terrain byte to blocked flag; -1 for a character that is not terrain.
int terrain(char c) {
    switch (c) {
    case '.':
    case 'G':
    case 'S': return 0;
    case '@':
    case 'O':
    case 'T':
    case 'W': return 1;
    default: return -1;
    }
}

std::string printable(char c) {
    char buf[16];
    if (c >= 0x21 && c < 0x7f) std::snprintf(buf, sizeof buf, "'%c'", c);
    else std::snprintf(buf, sizeof buf, "byte 0x%02x", unsigned(static_cast<unsigned char>(c)));
    return buf;
}

} // namespace

rsr_status parse_map(const char *text, size_t length, Grid *grid) {
    LineReader lines(text, length);
    const char *line;
    size_t len;
    long long width = -1, height = -1;
    bool have_type = false;

    // Header: "type", "height", "width" in any order, then "map".
    for (;;) {
        if (!lines.next(&line, &len))
            return fail(RSR_ERR_PARSE, "line %d: end of text before the 'map' line",
                        lines.number() + 1);
        if (blank(line, len)) continue;
        const char *value;
        size_t vlen;
        std::string key = header_key(line, len, &value, &vlen);
        if (key == "map") {
            if (vlen != 0)
                return fail(RSR_ERR_PARSE, "line %d: unexpected text after 'map'", lines.number());
            break;
        }
        if (key == "type") {
            if (vlen == 0)
                return fail(RSR_ERR_PARSE, "line %d: 'type' needs a value", lines.number());
            have_type = true;
            continue;
        }
        if (key == "height" || key == "width") {
            long long v;
            if (!parse_int(value, vlen, &v))
                return fail(RSR_ERR_PARSE, "line %d: %s is not a number", lines.number(),
                            key.c_str());
            if (v <= 0)
                return fail(RSR_ERR_PARSE, "line %d: %s %lld must be positive", lines.number(),
                            key.c_str(), v);
            if (v > RSR_MAX_SIDE)
                return fail(RSR_ERR_PARSE, "line %d: %s %lld exceeds the maximum %d",
                            lines.number(), key.c_str(), v, RSR_MAX_SIDE);
            (key == "height" ? height : width) = v;
            continue;
        }
        return fail(RSR_ERR_PARSE, "line %d: unknown header '%.40s'", lines.number(), key.c_str());
    }
    if (!have_type)
        return fail(RSR_ERR_PARSE, "line %d: header has no 'type' line", lines.number());
    if (height < 0)
        return fail(RSR_ERR_PARSE, "line %d: header has no 'height' line", lines.number());
    if (width < 0)
        return fail(RSR_ERR_PARSE, "line %d: header has no 'width' line", lines.number());
    if (const char *why = check_dimensions(width, height))
        return fail(RSR_ERR_PARSE, "line %d: map %lldx%lld %s", lines.number(), width, height, why);
    // Reject a huge header on a short text before allocating for it.
    if (lines.remaining() < size_t(width) * size_t(height))
        return fail(RSR_ERR_PARSE, "line %d: text too short for %lld rows of %lld cells",
                    lines.number() + 1, height, width);

    Grid g{int32_t(width), int32_t(height)};
    for (int32_t y = 0; y < g.height; ++y) {
        if (!lines.next(&line, &len))
            return fail(RSR_ERR_PARSE, "line %d: map has %d rows, expected %lld",
                        lines.number() + 1, y, height);
        if (len != size_t(width))
            return fail(RSR_ERR_PARSE, "line %d: row has %zu cells, expected %lld", lines.number(),
                        len, width);
        uint8_t *row = &g.blocked[g.index(0, y)];
        for (int32_t x = 0; x < g.width; ++x) {
            int t = terrain(line[x]);
            if (t < 0)
                return fail(RSR_ERR_PARSE, "line %d: column %d: %s is not a terrain character",
                            lines.number(), x + 1, printable(line[x]).c_str());
            row[x] = uint8_t(t);
        }
    }
    while (lines.next(&line, &len))
        if (!blank(line, len))
            return fail(RSR_ERR_PARSE, "line %d: text after the last of %lld rows", lines.number(),
                        height);
    *grid = std::move(g);
    return RSR_OK;
}

} // namespace rsr
