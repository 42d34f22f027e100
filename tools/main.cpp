// SPDX-License-Identifier: MIT
// rsr: the command-line front end of librsr. Dispatches to a subcommand.
#include <cstdio>
#include <cstring>

#include <rsr.h>

#include "commands.hpp"
#include "common.hpp"

namespace {

struct Command {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
};

// One row per subcommand; `rsr --help` lists them in this order.
const Command kCommands[] = {
    {"path", tools::cmd_path, "find one optimal path on a map"},
    {"scen", tools::cmd_scen, "run Moving AI scenario files and check the published optima"},
    {"render", tools::cmd_render,
     "draw a map's RSR rectangles, retained nodes and a path (SVG, PNG)"},
};

void usage(FILE *out) {
    std::fprintf(out, "usage: rsr COMMAND [ARGS...]   (rsr COMMAND --help for details)\n\n");
    for (const Command &c : kCommands) std::fprintf(out, "  %-8s %s\n", c.name, c.summary);
    std::fprintf(out,
                 "\nThe benchmarks are a separate program, rsr-bench, built in the source tree\n"
                 "and not installed (bench/ in the sources).\n");
    std::fprintf(out, "\nlibrsr %s\n", rsr_version());
}

} // namespace

int main(int argc, char **argv) {
    if (argc < 2) {
        usage(stderr);
        return tools::kExitUsage;
    }
    if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        usage(stdout);
        return tools::kExitOk;
    }
    if (!std::strcmp(argv[1], "--version")) {
        std::printf("rsr (librsr) %s\n", rsr_version());
        return tools::kExitOk;
    }
    for (const Command &c : kCommands)
        if (!std::strcmp(argv[1], c.name)) return c.run(argc - 2, argv + 2);
    std::fprintf(stderr, "rsr: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return tools::kExitUsage;
}
