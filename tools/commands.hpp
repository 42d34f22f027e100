// SPDX-License-Identifier: MIT
// The rsr subcommands. Each takes the arguments after its name and returns
// the process exit code (tools::kExit*). To add one, declare it here, define
// it in its own .cpp (listed in tools/meson.build) and add a row to
// kCommands in tools/main.cpp.
#pragma once

namespace tools {

int cmd_path(int argc, char **argv);
int cmd_scen(int argc, char **argv);
int cmd_render(int argc, char **argv);

} // namespace tools
