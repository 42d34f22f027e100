// SPDX-License-Identifier: MIT
// rsr render: a picture of what RSR did to a map. Blocked cells dark, each
// rectangle of the decomposition in its own pale colour with an outline,
// the retained perimeter nodes as dots, and optionally one optimal path.
// SVG is written by hand (always available); PNG goes through libpng when
// the build found it (meson option `png`).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#if RSR_HAVE_PNG
#include <png.h>
#endif

#include "commands.hpp"
#include "common.hpp"

namespace tools {

namespace {

const char kRenderHelp[] =
    "usage: rsr render MAP [--path SX SY GX GY] [--out FILE.png|FILE.svg] [--4] [--scale N]\n"
    "\n"
    "Preprocesses the Moving AI map MAP and draws it: blocked cells dark, every\n"
    "rectangle of the decomposition in a pale colour with an outline, retained\n"
    "perimeter nodes as dark dots, and with --path the optimal path from\n"
    "(SX, SY) to (GX, GY) in red (start green, goal blue).\n"
    "\n"
    "  --out FILE  where to write; the extension picks the format: .svg (always\n"
    "              available) or .png (when rsr was built with libpng).\n"
    "              Default: MAP's file name with .svg, in the current folder\n"
    "  --4         4-connected moves only (default: 8-connected)\n"
    "  --scale N   pixels per cell, 1 to 64 (default: about 1024 pixels across)\n"
    "\n"
    "Exit status: 0 written, 1 no path between the cells (the map is still\n"
    "written), 2 usage or input error.\n";

// Keeps the PNG canvas (3 bytes a pixel) under 1.2 GB on the largest maps.
constexpr int64_t kMaxPixelsAcross = 20000;

struct Rgb {
    uint8_t r, g, b;
};

const Rgb kBlocked = {0x3a, 0x3a, 0x3f};
const Rgb kOutline = {0x8c, 0x8c, 0x96};
const Rgb kRetained = {0x1f, 0x2a, 0x44};
const Rgb kPath = {0xd6, 0x27, 0x28};
const Rgb kStart = {0x2c, 0xa0, 0x2c};
const Rgb kGoal = {0x1f, 0x77, 0xb4};

// Pale colours, so that dots and the path stand out on every rectangle.
const Rgb kPalette[] = {{0xf6, 0xe3, 0xb4}, {0xc9, 0xe4, 0xca}, {0xc6, 0xdb, 0xef},
                        {0xf4, 0xcc, 0xcc}, {0xe1, 0xd5, 0xe7}, {0xd9, 0xee, 0xe1},
                        {0xfb, 0xe0, 0xc8}, {0xe6, 0xe6, 0xc3}};

// Neighbouring rectangles get nearby ids, so spread them with a multiplicative hash.
Rgb rect_colour(int32_t id) {
    return kPalette[(uint32_t(id) * 2654435761u >> 16) % (sizeof kPalette / sizeof kPalette[0])];
}

// Map file names go into the SVG as text.
std::string xml_escape(const std::string &text) {
    std::string out;
    for (char ch : text) {
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += ch;
        }
    }
    return out;
}

std::string hex(Rgb c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
    return buf;
}

struct Rect {
    int32_t x, y, w, h;
};

// What a picture shows, read from the map through the public API.
struct Scene {
    std::string name;
    Cells cells;
    std::vector<int32_t> rect_of;    // per cell, -1 for blocked
    std::map<int32_t, Rect> rects;   // by id
    std::vector<rsr_point> retained; // retained perimeter nodes
    std::vector<rsr_point> path;     // empty without --path or when none exists
    double cost = 0;
    bool has_query = false;
    rsr_point start{0, 0}, goal{0, 0};
};

bool read_scene(const rsr_map *map, Scene &s) {
    s.cells = read_cells(map);
    const Cells &c = s.cells;
    s.rect_of.assign(c.blocked.size(), -1);
    for (int32_t y = 0; y < c.height; ++y)
        for (int32_t x = 0; x < c.width; ++x) {
            const int32_t id = rsr_map_rectangle_at(map, x, y);
            s.rect_of[size_t(y) * size_t(c.width) + size_t(x)] = id;
            if (rsr_map_is_retained(map, x, y)) s.retained.push_back({x, y});
            if (id < 0 || s.rects.count(id)) continue;
            Rect r;
            if (rsr_map_rectangle(map, id, &r.x, &r.y, &r.w, &r.h) != RSR_OK) return false;
            s.rects[id] = r;
        }
    return true;
}

// ---- SVG -------------------------------------------------------------------

// In cell units: the viewBox is the map, width and height scale it.
bool write_svg(const Scene &s, int scale, const std::string &out) {
    FILE *f = std::fopen(out.c_str(), "w");
    if (!f) return false;
    const int32_t w = s.cells.width, h = s.cells.height;
    const double caption = 14.0 / scale; // a 14 px line of text below the map
    std::fprintf(f,
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                 "viewBox=\"0 0 %d %.4f\" shape-rendering=\"crispEdges\">\n",
                 w * scale, int(h * scale + 18), w, h + 18.0 / scale);
    const std::string name = xml_escape(s.name);
    std::fprintf(f, "<title>%s: RSR decomposition</title>\n", name.c_str());
    std::fprintf(f, "<rect width=\"%d\" height=\"%d\" fill=\"%s\"/>\n", w, h,
                 hex(kBlocked).c_str());
    std::fprintf(f, "<g stroke=\"%s\" stroke-width=\"%.4f\">\n", hex(kOutline).c_str(),
                 scale >= 4 ? 1.0 / scale : 0.0);
    for (const auto &kv : s.rects) {
        const Rect &r = kv.second;
        std::fprintf(f, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"%s\"/>\n", r.x,
                     r.y, r.w, r.h, hex(rect_colour(kv.first)).c_str());
    }
    std::fprintf(f, "</g>\n");
    // One path element for every dot keeps the file small on big maps.
    std::fprintf(f, "<path fill=\"%s\" d=\"", hex(kRetained).c_str());
    for (const rsr_point &p : s.retained) std::fprintf(f, "M%d.3 %d.3h.4v.4h-.4z", p.x, p.y);
    std::fprintf(f, "\"/>\n");
    if (!s.path.empty()) {
        std::fprintf(f,
                     "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.3f\" "
                     "stroke-linejoin=\"round\" shape-rendering=\"auto\" points=\"",
                     hex(kPath).c_str(), scale >= 4 ? 0.3 : 1.2);
        for (const rsr_point &p : s.path) std::fprintf(f, "%d.5,%d.5 ", p.x, p.y);
        std::fprintf(f, "\"/>\n");
    }
    if (s.has_query) {
        std::fprintf(f, "<circle cx=\"%d.5\" cy=\"%d.5\" r=\"0.8\" fill=\"%s\"/>\n", s.start.x,
                     s.start.y, hex(kStart).c_str());
        std::fprintf(f, "<circle cx=\"%d.5\" cy=\"%d.5\" r=\"0.8\" fill=\"%s\"/>\n", s.goal.x,
                     s.goal.y, hex(kGoal).c_str());
    }
    std::fprintf(f,
                 "<text x=\"%.4f\" y=\"%.4f\" font-family=\"sans-serif\" font-size=\"%.4f\">"
                 "%s: %zu rectangles, %zu retained nodes",
                 2.0 / scale, h + caption, 12.0 / scale, name.c_str(), s.rects.size(),
                 s.retained.size());
    if (!s.path.empty()) std::fprintf(f, ", path cost %.2f", s.cost);
    std::fprintf(f, "</text>\n</svg>\n");
    return std::fclose(f) == 0;
}

// ---- raster ------------------------------------------------------------------

// Only PNG output needs a raster.
#if RSR_HAVE_PNG

struct Canvas {
    int32_t w, h; // pixels
    std::vector<uint8_t> rgb;
    Canvas(int32_t width, int32_t height)
        : w(width), h(height), rgb(size_t(width) * size_t(height) * 3) {}
    void put(int32_t x, int32_t y, Rgb c) {
        if (x < 0 || y < 0 || x >= w || y >= h) return;
        uint8_t *p = &rgb[(size_t(y) * size_t(w) + size_t(x)) * 3];
        p[0] = c.r, p[1] = c.g, p[2] = c.b;
    }
    void box(int32_t x, int32_t y, int32_t bw, int32_t bh, Rgb c) {
        for (int32_t j = 0; j < bh; ++j)
            for (int32_t i = 0; i < bw; ++i) put(x + i, y + j, c);
    }
};

// A brush of side `pen` dragged between two cell centres in `scale` steps.
void segment(Canvas &cv, int scale, int pen, rsr_point a, rsr_point b) {
    for (int t = 0; t <= scale; ++t) {
        const int32_t x = a.x * scale + scale / 2 + (b.x - a.x) * t;
        const int32_t y = a.y * scale + scale / 2 + (b.y - a.y) * t;
        cv.box(x - pen / 2, y - pen / 2, pen, pen, kPath);
    }
}

Canvas rasterize(const Scene &s, int scale) {
    Canvas cv(s.cells.width * scale, s.cells.height * scale);
    cv.box(0, 0, cv.w, cv.h, kBlocked);
    for (const auto &kv : s.rects) {
        const Rect &r = kv.second;
        cv.box(r.x * scale, r.y * scale, r.w * scale, r.h * scale, rect_colour(kv.first));
        if (scale < 4) continue; // outlines would cover the colours
        cv.box(r.x * scale, r.y * scale, r.w * scale, 1, kOutline);
        cv.box(r.x * scale, r.y * scale, 1, r.h * scale, kOutline);
        cv.box(r.x * scale, (r.y + r.h) * scale - 1, r.w * scale, 1, kOutline);
        cv.box((r.x + r.w) * scale - 1, r.y * scale, 1, r.h * scale, kOutline);
    }
    const int dot = scale >= 3 ? scale / 2 : 1;
    for (const rsr_point &p : s.retained)
        cv.box(p.x * scale + (scale - dot) / 2, p.y * scale + (scale - dot) / 2, dot, dot,
               kRetained);
    const int pen = scale >= 4 ? scale / 4 + 1 : 2; // 1 px disappears among the dots
    for (size_t i = 1; i < s.path.size(); ++i) segment(cv, scale, pen, s.path[i - 1], s.path[i]);
    if (s.has_query) {
        const int mark = std::max(7, scale + scale / 2);
        cv.box(s.start.x * scale + scale / 2 - mark / 2, s.start.y * scale + scale / 2 - mark / 2,
               mark, mark, kStart);
        cv.box(s.goal.x * scale + scale / 2 - mark / 2, s.goal.y * scale + scale / 2 - mark / 2,
               mark, mark, kGoal);
    }
    return cv;
}

// libpng reports errors by longjmp back here; this frame holds nothing with
// a destructor and changes no local after setjmp, so the jump is safe.
bool encode_png(png_structp png, png_infop info, FILE *f, const Canvas &cv, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, f);
    png_set_IHDR(png, info, png_uint_32(cv.w), png_uint_32(cv.h), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_rows(png, info, rows);
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    return true;
}

bool write_png(const Canvas &cv, const std::string &out) {
    FILE *f = std::fopen(out.c_str(), "wb");
    if (!f) return false;
    std::vector<png_bytep> rows(size_t(cv.h));
    for (int32_t y = 0; y < cv.h; ++y)
        rows[size_t(y)] = const_cast<png_bytep>(&cv.rgb[size_t(y) * size_t(cv.w) * 3]);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    const bool ok = png && info && encode_png(png, info, f, cv, rows.data());
    png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
    return std::fclose(f) == 0 && ok;
}
#endif

bool ends_with(const std::string &s, const char *suffix) {
    const size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

std::string default_out(const std::string &map_path) {
    std::string name = base_name(map_path);
    if (ends_with(name, ".map")) name.resize(name.size() - 4);
    return name + ".svg";
}

// The query, when asked for: fills the scene's path; false only on a library error.
bool add_path(const rsr_map *map, Scene &s, bool &no_path) {
    rsr_path *path = nullptr;
    if (rsr_path_create(&path) != RSR_OK) return false;
    const rsr_status st = rsr_find_path(map, s.start.x, s.start.y, s.goal.x, s.goal.y, path);
    no_path = st == RSR_ERR_NO_PATH;
    if (st == RSR_OK) {
        s.path.assign(rsr_path_points(path), rsr_path_points(path) + rsr_path_size(path));
        s.cost = rsr_path_cost(path);
    }
    rsr_path_destroy(path);
    return st == RSR_OK || no_path;
}

int draw(const rsr_map *map, Scene &s, int scale, const std::string &out) {
    bool no_path = false;
    if (!read_scene(map, s)) return fail("rsr render", "cannot read the decomposition", true);
    if (s.has_query && !add_path(map, s, no_path)) return fail("rsr render", "query failed", true);
    bool ok;
    if (ends_with(out, ".svg")) {
        ok = write_svg(s, scale, out);
    } else {
#if RSR_HAVE_PNG
        ok = write_png(rasterize(s, scale), out);
#else
        return fail("rsr render", "this rsr was built without libpng: write an .svg instead");
#endif
    }
    if (!ok) return fail("rsr render", "cannot write " + out);
    std::printf("wrote %s: %dx%d cells at %d px, %zu rectangles, %zu retained nodes", out.c_str(),
                s.cells.width, s.cells.height, scale, s.rects.size(), s.retained.size());
    if (s.has_query) {
        if (no_path)
            std::printf(", no path from (%d, %d) to (%d, %d)", s.start.x, s.start.y, s.goal.x,
                        s.goal.y);
        else std::printf(", path cost %.6f over %zu cells", s.cost, s.path.size());
    }
    std::printf("\n");
    return no_path ? kExitMismatch : kExitOk;
}

} // namespace

int cmd_render(int argc, char **argv) {
    const Args args(argc, argv, {"--out", "--scale"});
    if (args.has("--help")) {
        std::fputs(kRenderHelp, stdout);
        return kExitOk;
    }
    const std::string bad = args.unknown({"--path", "--out", "--4", "--scale"});
    if (!bad.empty())
        return fail("rsr render", "unknown option " + bad + " (see rsr render --help)");
    const auto &pos = args.positional();
    Scene s;
    s.has_query = args.has("--path");
    if (pos.size() != (s.has_query ? 5u : 1u))
        return fail("rsr render", s.has_query ? "--path needs SX SY GX GY after MAP"
                                              : "expected MAP (see rsr render --help)");
    int32_t c[4] = {0, 0, 0, 0};
    for (size_t i = 1; i < pos.size(); ++i)
        if (!parse_int(pos[i], c[i - 1]))
            return fail("rsr render", "'" + pos[i] + "' is not a coordinate");
    s.start = {c[0], c[1]};
    s.goal = {c[2], c[3]};
    const std::string out = args.get("--out", default_out(pos[0]));
    if (!ends_with(out, ".svg") && !ends_with(out, ".png"))
        return fail("rsr render", "--out must name a .svg or .png file, not '" + out + "'");
    bool ok = true;
    const long scale_arg = args.get_long("--scale", 0, ok);
    if (!ok || scale_arg > 64 || (args.has("--scale") && scale_arg < 1))
        return fail("rsr render", "--scale must be a whole number from 1 to 64");

    const rsr_neighborhood nb = args.has("--4") ? RSR_NEIGHBORHOOD_4 : RSR_NEIGHBORHOOD_8;
    rsr_map *map = nullptr;
    if (rsr_map_load(pos[0].c_str(), nb, &map) != RSR_OK)
        return fail("rsr render", "cannot load map", true);
    int rc;
    if (rsr_preprocess(map) != RSR_OK) {
        rc = fail("rsr render", "cannot preprocess the map", true);
    } else {
        const int32_t side = std::max(rsr_map_width(map), rsr_map_height(map));
        const int scale = scale_arg ? int(scale_arg)
                                    : int(std::min<int32_t>(16, std::max<int32_t>(1, 1024 / side)));
        s.name = base_name(pos[0]);
        if (int64_t(side) * scale > kMaxPixelsAcross)
            rc =
                fail("rsr render", "the picture would be over " + std::to_string(kMaxPixelsAcross) +
                                       " pixels across: use a smaller --scale");
        else rc = draw(map, s, scale, out);
    }
    rsr_map_destroy(map);
    return rc;
}

} // namespace tools
