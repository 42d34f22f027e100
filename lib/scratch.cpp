// SPDX-License-Identifier: MIT
#include "scratch.hpp"

namespace rsr {

void SearchScratch::begin(size_t cells) {
    if (nodes.size() < cells) nodes.resize(cells, NodeRecord{0.0, 0, 0, 0});
    // Stamps advance by two per search; on wrap-around, forget everything.
    if (closed_stamp >= UINT32_MAX - 2) {
        for (NodeRecord &n : nodes) n.stamp = 0;
        closed_stamp = 0;
    }
    open_stamp = closed_stamp + 1;
    closed_stamp = closed_stamp + 2;
    open.clear();
}

} // namespace rsr
