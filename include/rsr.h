/*
 * librsr: optimal grid pathfinding with Rectangular Symmetry Reduction.
 * SPDX-License-Identifier: MIT
 *
 * One header, C99. Every symbol carries the rsr_ prefix, every macro and
 * enum value RSR_. Handles are opaque; the public structs are small: some
 * are frozen (rsr_point, rsr_query), the one that grows (rsr_request)
 * carries its own size. Status numbers never change; new ones get new
 * numbers.
 *
 * Ownership: every rsr_*_create has an rsr_*_destroy that accepts NULL. On
 * any failure an out parameter is set to NULL and nothing leaks.
 *
 * Threads: functions taking a `const rsr_map *` may run concurrently on the
 * same map, each thread with its own rsr_path. Functions taking a mutable
 * `rsr_map *` (preprocess, updates, options) need exclusive access: the
 * caller stops every query on that map first.
 *
 * Topics, in this order: status and versions; maps; preprocessing, options
 * and statistics; updates and maintenance; connected components; agents of
 * several sizes; queries; paths; batches; time-sliced queries.
 */
#ifndef RSR_H
#define RSR_H

#include <stddef.h>
#include <stdint.h>

#include "rsr-version.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @defgroup core Status, errors and versions
 * @{
 */

/** Result of every fallible call. @since 0.1 */
typedef enum rsr_status {
    RSR_OK = 0,
    RSR_ERR_INVALID_ARGUMENT = -1, /**< NULL pointer, bad size, bad enum value */
    RSR_ERR_OUT_OF_MEMORY = -2,    /**< an allocation failed; nothing changed */
    RSR_ERR_OUT_OF_BOUNDS = -3,    /**< a coordinate outside the map */
    RSR_ERR_BLOCKED = -4,          /**< start or goal is a blocked cell */
    RSR_ERR_NO_PATH = -5,          /**< start and goal are not connected */
    RSR_ERR_PARSE = -6,            /**< malformed map text */
    RSR_ERR_IO = -7,               /**< a file could not be read */
    RSR_ERR_NOT_PREPROCESSED = -8, /**< RSR asked for on a map without rsr_preprocess */
    RSR_ERR_INTERNAL = -9,         /**< a bug in librsr: please report it */
    /** a time-sliced search needs more steps (not an error) @since 0.2 */
    RSR_IN_PROGRESS = 1,
    /** the map changed since the time-sliced search began; it is cancelled @since 0.2 */
    RSR_ERR_MAP_CHANGED = -10,
    /** the search spent its rsr_request::max_expansions without an answer @since 0.3 */
    RSR_ERR_BUDGET = -11
} rsr_status;

/**
 * A short English description of @p status ("out of memory"). Never NULL,
 * also for values this version does not know. Static storage. @since 0.1
 */
const char *rsr_status_string(rsr_status status);

/**
 * Detail of the most recent failed call on the calling thread, such as
 * "line 7: row has 511 cells, expected 512". Never NULL: "" when no call has
 * failed on this thread. Successful calls leave it alone. The string is
 * thread-local and valid until the next librsr call on the same thread.
 * @since 0.1
 */
const char *rsr_last_error(void);

/** Runtime version as "MAJOR.MINOR.PATCH". Static storage. @since 0.1 */
const char *rsr_version(void);

/**
 * Runtime version as RSR_VERSION_NUMBER encodes it (major * 10000 +
 * minor * 100 + patch); compare with the compile-time RSR_VERSION_NUMBER.
 * @since 0.1
 */
uint32_t rsr_version_number(void);

/** @} */

/**
 * @defgroup maps Maps
 * @{
 */

/** An opaque grid map with its (optional) RSR structures. @since 0.1 */
typedef struct rsr_map rsr_map;

/** Which moves are legal. @since 0.1 */
typedef enum rsr_neighborhood {
    RSR_NEIGHBORHOOD_4 = 4, /**< N E S W, cost 1 */
    /** plus diagonals at cost sqrt(2); a diagonal needs both orthogonal cells free */
    RSR_NEIGHBORHOOD_8 = 8
} rsr_neighborhood;

/** A cell: x is the column, y the row, (0, 0) the top-left cell. @since 0.1 */
typedef struct rsr_point {
    int32_t x; /**< column, 0 at the left */
    int32_t y; /**< row, 0 at the top */
} rsr_point;

/** Largest accepted width or height. @since 0.1 */
#define RSR_MAX_SIDE 65536
/** Largest accepted width * height (2^28 cells). @since 0.1 */
#define RSR_MAX_CELLS 268435456

/**
 * Creates a map of @p width x @p height cells. @p blocked holds width*height
 * bytes, row-major, nonzero = blocked; NULL makes every cell free. The bytes
 * are copied. Sizes must be positive, at most RSR_MAX_SIDE each and
 * RSR_MAX_CELLS together. On success *out owns a new map the caller frees
 * with rsr_map_destroy. Errors: RSR_ERR_INVALID_ARGUMENT (NULL out, size out
 * of range, nb not 4 or 8), RSR_ERR_OUT_OF_MEMORY. Any thread. @since 0.1
 */
rsr_status rsr_map_create(int32_t width, int32_t height, const uint8_t *blocked,
                          rsr_neighborhood nb, rsr_map **out);

/**
 * Loads a Moving AI .map file (`type octile`, `height H`, `width W`, `map`,
 * then H rows of W characters; free: . G S; blocked: @ O T W). Errors:
 * RSR_ERR_IO when the file cannot be read, RSR_ERR_PARSE with the line in
 * rsr_last_error(). @since 0.1
 */
rsr_status rsr_map_load(const char *path, rsr_neighborhood nb, rsr_map **out);

/**
 * As rsr_map_load, from @p length bytes of text (need not be NUL-terminated),
 * read during the call only. Errors: RSR_ERR_INVALID_ARGUMENT (NULL text or
 * out, bad nb), RSR_ERR_PARSE with the line in rsr_last_error(). @since 0.1
 */
rsr_status rsr_map_parse(const char *text, size_t length, rsr_neighborhood nb, rsr_map **out);

/**
 * Creates an independent copy of @p map, RSR structures and options
 * included. Shared access to @p map (queries may run on it meanwhile);
 * *out is the caller's, freed with rsr_map_destroy. @since 0.1
 */
rsr_status rsr_map_copy(const rsr_map *map, rsr_map **out);

/** Frees @p map. NULL is fine. Exclusive access: no query may be running on it. @since 0.1 */
void rsr_map_destroy(rsr_map *map);

/** Width in cells, 0 for NULL. @since 0.1 */
int32_t rsr_map_width(const rsr_map *map);
/** Height in cells, 0 for NULL. @since 0.1 */
int32_t rsr_map_height(const rsr_map *map);
/** The map's neighbourhood; RSR_NEIGHBORHOOD_8 for NULL. @since 0.1 */
rsr_neighborhood rsr_map_neighborhood(const rsr_map *map);
/** 1 when (x, y) is blocked or outside the map (or map is NULL), 0 when free. @since 0.1 */
int rsr_map_is_blocked(const rsr_map *map, int32_t x, int32_t y);

/** @} */

/**
 * @defgroup rsr Preprocessing, options and map statistics
 * @{
 */

/** Per-map switches, set with rsr_map_set_option. @since 0.1 */
typedef enum rsr_option {
    /** 1 (default): keep only perimeter cells with a neighbour in another rectangle. */
    RSR_OPTION_PERIMETER_REDUCTION = 1,
    /** 1 (default): inside a rectangle, skip macro edges a neighbour already offers. */
    RSR_OPTION_ONLINE_PRUNING = 2,
    /** 1 (default): merge rectangles that share a whole side after the greedy pass. */
    RSR_OPTION_MERGE_RECTANGLES = 3,
    /**
     * 1 (default): rsr_preprocess also builds the run ends of
     * RSR_ALGORITHM_JPS_PLUS (about 1.5 bytes a cell) and every update
     * repairs them along the runs it changes, which on large open maps
     * without rectangles is most of an update's time. 0 for maps that
     * change more than they are queried: no run ends, JPS+ answers
     * RSR_ERR_NOT_PREPROCESSED, the default is chosen among JPS, RSR and
     * A*. Changing it on a preprocessed map rebuilds. @since 0.2
     */
    RSR_OPTION_RUN_ENDS = 4,
    /**
     * 1 (default): on maps of at least 2^20 cells, rsr_preprocess (and a
     * rebuild by rsr_map_set_option) builds the run ends on a second thread
     * while the calling thread builds the decomposition, then computes the
     * retained flags in two halves on two threads, joining each thread
     * before going on. 0: everything on the calling thread, for callers
     * that budget their own threads. Nothing else in librsr starts a
     * thread but the batch calls, which are told how many. The result is
     * the same either way. Changing it rebuilds nothing. @since 0.2
     */
    RSR_OPTION_PARALLEL_PREPROCESS = 5,
    /**
     * 1 (default): rsr_preprocess builds the rectangle decomposition that
     * RSR_ALGORITHM_RSR searches, and every update repairs it. 0 for maps
     * whose default search is not RSR (RSR_MAP_STAT_DEFAULT_ALGORITHM):
     * rsr_preprocess builds only the run ends and the default is chosen
     * among JPS, JPS+ and A*, so preprocessing, memory and a large map's
     * updates cost what those need; RSR_ALGORITHM_RSR then answers
     * RSR_ERR_NOT_PREPROCESSED, the rectangle statistics and accessors
     * report none, and rsr_map_is_preprocessed is still 1. Changing it on
     * a preprocessed map rebuilds. @since 0.2
     */
    RSR_OPTION_RECTANGLES = 6,
    /**
     * 1 (default): rsr_preprocess also places the landmarks of
     * RSR_ALGORITHM_JPS_LANDMARKS (with run ends and rectangles on, on maps
     * of at most 2^22 cells): up to four, as many as keep the whole map
     * within 16 bytes a cell (each costs 2 bytes a cell, and a Dijkstra
     * over the map at rsr_preprocess; RSR_MAP_STAT_LANDMARKS says how
     * many), and every update that frees cells repairs them. 0: none, for
     * maps that change more than they are queried. Changing it on a
     * preprocessed map rebuilds. @since 0.2
     */
    RSR_OPTION_LANDMARKS = 7
} rsr_option;

/**
 * Builds the RSR structures (decomposition into empty rectangles and
 * retained perimeter nodes, and what the options above ask for), then runs
 * probe queries to choose what rsr_find_path runs on this map
 * (RSR_ALGORITHM_AUTO): by the work they count (nodes expanded and
 * generated, jumps scanned, words read), weighted by fixed costs, never
 * by a clock, so the same cells give the same choice on every machine,
 * thread count and load. Idempotent: a second call on an unchanged map
 * does nothing. Exclusive access. On failure the map stays as it was.
 * @since 0.1
 */
rsr_status rsr_preprocess(rsr_map *map);

/** 1 when the map has RSR structures (rsr_preprocess succeeded), else 0. @since 0.1 */
int rsr_map_is_preprocessed(const rsr_map *map);

/**
 * Sets option @p key to @p value (0 or 1). Takes effect at once: changing
 * perimeter reduction, merging or run ends on a preprocessed map rebuilds
 * what depends on it. Errors: RSR_ERR_INVALID_ARGUMENT (NULL map, unknown key,
 * value not 0 or 1), RSR_ERR_OUT_OF_MEMORY when the rebuild fails (option
 * and structures then unchanged). Exclusive access. @since 0.1
 */
rsr_status rsr_map_set_option(rsr_map *map, rsr_option key, int value);

/**
 * Reads option @p key into *value. Errors: RSR_ERR_INVALID_ARGUMENT for a
 * NULL map or value, or an unknown key. Shared access. @since 0.1
 */
rsr_status rsr_map_get_option(const rsr_map *map, rsr_option key, int *value);

/** Map statistics, read with rsr_map_get_stat. @since 0.1 */
typedef enum rsr_map_stat {
    RSR_MAP_STAT_FREE_CELLS = 1, /**< free cells of the grid */
    RSR_MAP_STAT_RECTANGLES = 2, /**< rectangles of the decomposition (0 if not preprocessed) */
    /** retained perimeter nodes (0 if not preprocessed); counted when asked, O(rectangles) */
    RSR_MAP_STAT_RETAINED = 3,
    RSR_MAP_STAT_MEMORY_BYTES = 4,  /**< bytes the map holds, grid and RSR structures */
    RSR_MAP_STAT_PREPROCESS_NS = 5, /**< wall time of the last full rsr_preprocess, in ns */
    /** rectangle ids in use or free: every id is below this (0 if not preprocessed) */
    RSR_MAP_STAT_RECTANGLE_SLOTS = 6,
    /**
     * the rsr_algorithm that RSR_ALGORITHM_AUTO (rsr_find_path) runs on this
     * map now: RSR_ALGORITHM_JPS until rsr_preprocess, then whichever of JPS,
     * JPS+, JPS pruned, JPS with landmarks, RSR, A* and (4-connected maps)
     * the wavefront cost least on probe queries there, by their counted
     * work (deterministic: the same cells give the same value on every
     * machine and under any load), or where
     * rsr_map_maintain last let them choose again after updates
     * (JPS+ in place of JPS pruned while there is no block tree, see
     * RSR_MAP_STAT_BLOCK_TREE). @since 0.2
     */
    RSR_MAP_STAT_DEFAULT_ALGORITHM = 7,
    /** connected components of the free cells (see rsr_map_component) @since 0.2 */
    RSR_MAP_STAT_COMPONENTS = 8,
    /**
     * 1 while the map has the block tree of RSR_ALGORITHM_JPS_PRUNED: from
     * rsr_preprocess (with run ends and rectangles) on, repaired by every
     * update; 0 without one (and after the rare update too large for the
     * repair's reserved room, until rsr_map_maintain or rsr_preprocess
     * builds it again). @since 0.2
     */
    RSR_MAP_STAT_BLOCK_TREE = 9,
    /**
     * landmarks RSR_ALGORITHM_JPS_LANDMARKS steers by now (0 to 4): 0
     * until rsr_preprocess, without RSR_OPTION_LANDMARKS, and on a map
     * above 2^22 cells or too small for one within 16 bytes a cell. A
     * landmark whose repair an update left for rsr_map_maintain is not
     * counted until it is done; one whose repair front outgrew its heap (a
     * 32nd of the map's cells, from 256 to 8192) is dropped until
     * rsr_map_maintain computes it again (or rsr_preprocess). @since 0.2
     */
    RSR_MAP_STAT_LANDMARKS = 10
} rsr_map_stat;

/**
 * Reads statistic @p key into *value. Errors: RSR_ERR_INVALID_ARGUMENT for a
 * NULL map or value, or an unknown key. Shared access. @since 0.1
 */
rsr_status rsr_map_get_stat(const rsr_map *map, rsr_map_stat key, uint64_t *value);

/**
 * Id of the rectangle holding (x, y), in [0, number of rectangle slots), or
 * -1 when the cell is blocked, outside, or the map has no rectangles (not
 * preprocessed, or RSR_OPTION_RECTANGLES off). @since 0.1
 */
int32_t rsr_map_rectangle_at(const rsr_map *map, int32_t x, int32_t y);

/**
 * Bounds of rectangle @p id: top-left cell and size. Errors:
 * RSR_ERR_OUT_OF_BOUNDS for an id that names no rectangle,
 * RSR_ERR_NOT_PREPROCESSED (also with RSR_OPTION_RECTANGLES off),
 * RSR_ERR_INVALID_ARGUMENT for NULL outputs. Ids
 * are below RSR_MAP_STAT_RECTANGLE_SLOTS and stable until the next update or
 * preprocess; after updates some ids in the range may be unused. @since 0.1
 */
rsr_status rsr_map_rectangle(const rsr_map *map, int32_t id, int32_t *x, int32_t *y, int32_t *width,
                             int32_t *height);

/** 1 when (x, y) is a retained node of the reduced graph, else 0. @since 0.1 */
int rsr_map_is_retained(const rsr_map *map, int32_t x, int32_t y);

/** @} */

/**
 * @defgroup updates Updates and maintenance
 * @{
 */

/**
 * Blocks (@p blocked nonzero) or frees one cell. On a preprocessed map it
 * repairs the decomposition locally (the rectangles within a few cells of
 * the change); later answers stay optimal. A cell already in the requested
 * state is a no-op. Local repairs drift from what a fresh decomposition
 * would give; calling rsr_preprocess after updates rebuilds from scratch.
 * Errors: RSR_ERR_INVALID_ARGUMENT (NULL map), RSR_ERR_OUT_OF_BOUNDS,
 * RSR_ERR_OUT_OF_MEMORY. Exclusive access: the caller stops every query on
 * this map (on every thread) first. On failure the map is unchanged.
 * @since 0.1
 */
rsr_status rsr_update_cell(rsr_map *map, int32_t x, int32_t y, int blocked);

/**
 * Sets a @p width x @p height block of cells at (x, y) at once from
 * @p blocked (width*height bytes, row-major, nonzero = blocked, read during
 * the call only); cheaper than the cells one by one. The whole block must
 * lie inside the map. Errors: RSR_ERR_INVALID_ARGUMENT (NULL, size not
 * positive), RSR_ERR_OUT_OF_BOUNDS, RSR_ERR_OUT_OF_MEMORY. Exclusive access,
 * as rsr_update_cell. On failure the map is unchanged. @since 0.1
 */
rsr_status rsr_update_region(rsr_map *map, int32_t x, int32_t y, int32_t width, int32_t height,
                             const uint8_t *blocked);

/**
 * Brings back what updates left short of a fresh rsr_preprocess. An
 * update that frees cells repairs the landmarks (RSR_OPTION_LANDMARKS) by
 * lowering the distances the new moves shorten, a few hundred cells a
 * landmark at most; a landmark whose repair needs more (a
 * door opened between two rooms the landmark reached the long way round)
 * is not used until it is done, and one whose repair outgrew its room is
 * dropped. Blocking leaves the distances lower than they are (still
 * bounds, weaker). Updates also repair the block tree
 * (RSR_ALGORITHM_JPS_PRUNED) coarser than a fresh one, so that it prunes
 * less. This computes every such landmark again, placed where
 * rsr_preprocess would place it now (one Dial's Dijkstra over the map
 * each; dropped ones come back), then builds the block tree again from
 * the rectangles, aside, and swaps it in; last, once those are fresh, it
 * lets rsr_preprocess's probe queries choose the default search again on
 * the map as it is now, one query at a time (updates can change which is
 * the fastest, so RSR_MAP_STAT_DEFAULT_ALGORITHM may change). The work is
 * cut into steps of counted work (cells of the map, rectangles, edges of
 * their graph) of some tens of microseconds each, kept in the map between
 * calls: each call takes one step (whatever @p max_ns, 0 too), then more
 * while @p max_ns lasts, and a probe query only where the call has taken
 * no step yet or what is left of @p max_ns covers the longest one yet. So
 * a call returns within @p max_ns and a step (or a probe query), and
 * called once a frame the backlog is done in about its work over
 * @p max_ns frames (doc/benchmarks.md gives the times). What it builds
 * depends on the map, never on @p max_ns: once
 * it returns RSR_OK the landmarks and the tree are those one call with
 * UINT64_MAX builds on the map as it is (a landmark finished before an
 * update that only freed cells keeps its place, as it would). An update
 * starts the step under way (a landmark's, the tree's, the probes') again.
 * A landmark is not used from the step that begins to write its values to
 * the one that ends them. Answers stay optimal either way; only their
 * speed waits for it. Returns RSR_OK when
 * nothing is left, RSR_IN_PROGRESS when something is;
 * RSR_ERR_INVALID_ARGUMENT for a NULL map,
 * RSR_ERR_OUT_OF_MEMORY when the room for a step cannot be had (nothing
 * changed, or the landmark under way dropped until the next call). A
 * time-sliced search goes on, except one pruned by the tree (JPS pruned,
 * JPS with landmarks) when this built the tree again or computed again a
 * landmark it steers by: its next step returns RSR_ERR_MAP_CHANGED.
 * Exclusive access, as rsr_update_cell. @since 0.2
 */
rsr_status rsr_map_maintain(rsr_map *map, uint64_t max_ns);

/** @} */

/**
 * @defgroup components Connected components
 * @{
 *
 * librsr keeps a connected-component label per free cell, under the map's
 * neighbourhood and its move rule (on 8-connected maps a diagonal past a
 * blocked corner joins nothing). rsr_find_path uses it to answer a query
 * between cells of different components with RSR_ERR_NO_PATH in O(1),
 * without searching. The labels are computed when the map is created
 * (one pass over it), kept current by updates that free cells
 * (at the cost of relabelling the smaller components they join) and by
 * updates that block one cell (when its neighbours do not stay connected
 * around it, floods from each side find out whether the sides still meet
 * and relabel a side cut off: about the cells of the smaller side). They
 * are recomputed by the first query after an update that
 * blocks more than one cell (a region) or whose floods would pass 2^20
 * cells: that query pays one pass over the map. Concurrent queries on one
 * map remain safe (a recomputation is serialised inside librsr).
 */

/**
 * Component id of cell (x, y): nonzero for a free cell, equal for two free
 * cells exactly when a path joins them; 0 for a blocked cell, a cell
 * outside the map, or a NULL map (and, exceptionally, when the labels
 * could not be computed for lack of memory). Ids are arbitrary and valid
 * until the next update of the map. Shared access. @since 0.2
 */
uint32_t rsr_map_component(const rsr_map *map, int32_t x, int32_t y);

/**
 * 1 when (ax, ay) and (bx, by) are free cells joined by a path, else 0
 * (blocked, outside the map, NULL map, different components). O(1) once
 * the labels are current. Shared access. @since 0.2
 */
int rsr_map_connected(const rsr_map *map, int32_t ax, int32_t ay, int32_t bx, int32_t by);

/** @} */

/**
 * @defgroup agents Agents of several sizes
 *
 * An agent of size k occupies a k x k square of cells. Everywhere in the
 * API it is named by its anchor, the square's top-left cell: the agent at
 * (x, y) covers columns x..x+k-1 and rows y..y+k-1, and paths list
 * anchors. An anchor is usable by size k when its square lies inside the
 * map and every cell of it is free. A size-k agent moves between usable
 * anchors like a one-cell agent between free cells: the same moves and
 * costs, and a diagonal needs both orthogonal anchors usable (no corner
 * cutting), so that the (k+1) x (k+1) box it sweeps is free.
 *
 * One map serves every size it has enabled. Enabling size k builds that
 * size's view (the inflated grid and, on a preprocessed map, its own
 * decomposition) under exclusive access, so that queries, which take a
 * const map and may run concurrently, never build anything. Afterwards
 * rsr_preprocess, rsr_map_set_option, rsr_update_cell, rsr_update_region
 * and rsr_map_copy carry every enabled size along: an update of one cell
 * costs at most about k^2 times a one-cell update per enabled size, and
 * RSR_MAP_STAT_MEMORY_BYTES counts the views. Size 1 is the map itself and
 * is always enabled. Queries name the size in rsr_request::agent_size.
 * @{
 */

/** Largest agent size. @since 0.2 */
#define RSR_MAX_AGENT_SIZE 8

/**
 * Enables agents of size @p size (1..RSR_MAX_AGENT_SIZE) on @p map: builds
 * their view now, preprocessed when the map is. Enabling a size already
 * enabled, or size 1, does nothing. Errors: RSR_ERR_INVALID_ARGUMENT (NULL
 * map, size out of range), RSR_ERR_OUT_OF_MEMORY (the map is then as it
 * was). Exclusive access. @since 0.2
 */
rsr_status rsr_map_enable_agent_size(rsr_map *map, int size);

/**
 * Frees the view of size @p size; a size not enabled is a no-op. Errors:
 * RSR_ERR_INVALID_ARGUMENT (NULL map, size out of range, or 1, which is
 * the map itself). Exclusive access. @since 0.2
 */
rsr_status rsr_map_disable_agent_size(rsr_map *map, int size);

/** 1 when @p size is enabled on @p map (always for 1), else 0 (also for NULL). @since 0.2 */
int rsr_map_agent_size_enabled(const rsr_map *map, int size);

/**
 * 1 when an agent of size @p size fits at anchor (x, y): its square lies
 * inside the map and is free; 0 otherwise (also for NULL or a size out of
 * range). Needs no enabled size. Shared access. @since 0.2
 */
int rsr_map_agent_fits(const rsr_map *map, int32_t x, int32_t y, int size);

/** @} */

/**
 * @defgroup queries Queries
 * @{
 *
 * One general query, rsr_find_path_request, takes an rsr_request: start,
 * goal, algorithm, agent size, whether the nearest reachable cell will do,
 * and an expansion budget, in any combination. The other entry points are
 * shorthands for one request each, with the same answers. Every answer is
 * optimal; a query never changes the map.
 */

/** An opaque path result plus reusable search scratch. @since 0.1 */
typedef struct rsr_path rsr_path;

/** Which search answers a query. @since 0.1 */
typedef enum rsr_algorithm {
    /**
     * The fastest search this library has for the map: jump point search on
     * a map never preprocessed; on a preprocessed map, JPS, JPS+, JPS
     * pruned, JPS with landmarks, RSR, A* or (4-connected maps) the
     * wavefront, whichever cost least on the probe queries of
     * rsr_preprocess (or rsr_map_maintain's after updates;
     * RSR_MAP_STAT_DEFAULT_ALGORITHM says which). Each probe's cost is
     * modelled from the work it counts (nodes expanded and generated, jumps
     * scanned, bit-grid words read, run steps), weighted by constants
     * fitted once on the Moving AI maps, never timed (doc/design.md says
     * how). The choice is deterministic: the same cells and the same calls
     * give the same default and the same paths on every machine, thread
     * count and load, however rsr_map_maintain's budgets spread the probes.
     * A later version of the library may choose otherwise: code that needs
     * the same cells across versions names an algorithm. Every answer is
     * optimal either way.
     */
    RSR_ALGORITHM_AUTO = 0,
    RSR_ALGORITHM_ASTAR = 1, /**< A* on the raw grid */
    RSR_ALGORITHM_RSR = 2,   /**< RSR; RSR_ERR_NOT_PREPROCESSED if the map has none */
    /** Jump point search on the raw grid; needs no rsr_preprocess. @since 0.2 */
    RSR_ALGORITHM_JPS = 3,
    /**
     * Jump point search with how every straight run ends precomputed (12
     * bits a cell, a byte on 4-connected maps; built by rsr_preprocess and
     * repaired by each update along the runs it changes), so the runs that
     * die are never scanned and a diagonal run hops 64 cells a word: the
     * same search as RSR_ALGORITHM_JPS, with fewer reads.
     * RSR_ERR_NOT_PREPROCESSED on a map without rsr_preprocess. @since 0.2
     */
    RSR_ALGORITHM_JPS_PLUS = 4,
    /**
     * RSR_ALGORITHM_JPS_PLUS generating no node in a rectangle that no
     * shortest path from start to goal can cross: rsr_preprocess joins the
     * rectangles a legal move connects into a graph and builds its block
     * tree (biconnected components, about 12 bytes a rectangle), and a
     * query keeps the blocks on the tree's path between the start's and
     * the goal's rectangles, which prunes dead-end rooms and side
     * branches. Where rsr_preprocess's probes find it pays, the search
     * also steers by the tree's cut rectangles between the two (every walk
     * crosses them, in order): a consistent lower bound on the distance
     * left, the search's heuristic, always optimal.
     * RSR_ERR_NOT_PREPROCESSED on a map without run ends or rectangles.
     * Updates repair the tree in place, never wrong but coarser (it merges
     * blocks, never splits one), so it prunes less after many updates
     * until rsr_map_maintain (or rsr_preprocess) builds it fresh; without
     * a tree (RSR_MAP_STAT_BLOCK_TREE 0) this answers as
     * RSR_ALGORITHM_JPS_PLUS. @since 0.2
     */
    RSR_ALGORITHM_JPS_PRUNED = 5,
    /**
     * 4-connected maps: A* in waves of equal f = g + h (Manhattan h), each
     * wave flooded along the rows 64 cells a machine word. Every move
     * changes f by 0 or 2, so a wave is the closure of the cells one step
     * back from the last wave under steps towards the goal, a sweep of
     * bit operations per quadrant around the goal. Needs no rsr_preprocess
     * and nothing per map beyond the grid's bits, so updates cost it
     * nothing. Fast where the heuristic is close (open and noisy maps),
     * hardly faster than A* where paths wind (mazes). An rsr_path spends 5
     * bits per cell of the map on it, at its first such query. Here an
     * expansion is one wave (in time-sliced steps too) and the cells it
     * reaches count as generated. On an 8-connected map it answers as
     * RSR_ALGORITHM_JPS. @since 0.2
     */
    RSR_ALGORITHM_WAVEFRONT = 6,
    /**
     * RSR_ALGORITHM_JPS_PRUNED steered by landmarks too: for a few cells
     * far apart (RSR_OPTION_LANDMARKS), every free cell keeps its distance
     * from each, in 16 bits, and the difference of two cells' distances
     * from one landmark is a lower bound on the distance between them (a
     * differential heuristic). Where walls make paths wind it is far closer
     * than the octile distance, so the search expands fewer nodes. The
     * heuristic is the larger of that bound and the corridor's, consistent,
     * so every answer is optimal. Updates keep it valid: a blocked cell
     * changes nothing, a freed one lowers the distances its new moves
     * shorten, outwards from it; a long repair waits for rsr_map_maintain,
     * and until then the search steers by the other landmarks
     * (RSR_MAP_STAT_LANDMARKS counts those in use). Answers as
     * RSR_ALGORITHM_JPS_PRUNED on a map without landmarks in use;
     * RSR_ERR_NOT_PREPROCESSED where that does.
     * @since 0.2
     */
    RSR_ALGORITHM_JPS_LANDMARKS = 7
} rsr_algorithm;

/** Bits of rsr_request::flags. @since 0.3 */
typedef enum rsr_request_flag {
    /**
     * When the goal cannot be reached (blocked, or in another component),
     * answer with an optimal path to the reachable cell nearest to it, as
     * rsr_find_path_nearest does, instead of RSR_ERR_NO_PATH or
     * RSR_ERR_BLOCKED; rsr_path_partial() then says 1. The goal must still
     * be inside the map. For agents of every size (on the size's anchors).
     */
    RSR_REQUEST_NEAREST = 1
} rsr_request_flag;

/**
 * One query, described once for every kind of call (one-shot, sliced,
 * batch). The struct grows at its end in later releases: the caller sets
 * @p size to sizeof(rsr_request) as it was compiled (RSR_REQUEST_INIT does),
 * and librsr reads only the fields that size covers, the rest taking
 * their defaults. Fields and their defaults (all zero but size,
 * algorithm's AUTO being 0 too, and agent_size 0 meaning 1). @since 0.3
 */
typedef struct rsr_request {
    uint32_t size;      /**< sizeof(rsr_request) as the caller compiled it */
    uint32_t flags;     /**< rsr_request_flag bits, 0 by default */
    int32_t sx;         /**< start column (an anchor for agents above one cell) */
    int32_t sy;         /**< start row */
    int32_t gx;         /**< goal column */
    int32_t gy;         /**< goal row */
    int32_t algorithm;  /**< an rsr_algorithm, RSR_ALGORITHM_AUTO (0) by default */
    int32_t agent_size; /**< 1..RSR_MAX_AGENT_SIZE; 0 means 1; above 1 must be enabled */
    /**
     * The most expansions the search may make (nodes taken off the open
     * list, as rsr_path_nodes_expanded counts them; all the searches of a
     * nearest query together); past it the query ends with RSR_ERR_BUDGET
     * and an empty path. 0: no limit. A time-sliced query counts every
     * step's expansions against it.
     */
    uint64_t max_expansions;
} rsr_request;

/**
 * An rsr_request from (sx, sy) to (gx, gy) with every other field at its
 * default, for initialising a variable: `rsr_request r =
 * RSR_REQUEST_INIT(0, 0, 9, 9); r.agent_size = 2;`. @since 0.3
 */
#define RSR_REQUEST_INIT(sx, sy, gx, gy)                                                           \
    { (uint32_t)sizeof(rsr_request), 0u, (sx), (sy), (gx), (gy), 0, 1, 0u }

/**
 * Creates an empty path object. Reuse one per thread across queries: its
 * scratch grows to the largest map it served and is then reused. Free with
 * rsr_path_destroy. @since 0.1
 */
rsr_status rsr_path_create(rsr_path **out);

/** Frees @p path. NULL is fine. @since 0.1 */
void rsr_path_destroy(rsr_path *path);

/**
 * Answers @p request on @p map into @p path (replacing its previous
 * result, and cancelling a time-sliced search under way on it): an
 * optimal path from the start to the goal by the request's algorithm, for
 * its agent size, to the nearest reachable cell when the goal cannot be
 * reached and RSR_REQUEST_NEAREST is set, within its expansion budget.
 * Errors: RSR_ERR_INVALID_ARGUMENT (NULL map, request or path, a size
 * field smaller than the 0.3 struct, unknown flags or algorithm, agent
 * size out of range or not enabled), RSR_ERR_OUT_OF_BOUNDS,
 * RSR_ERR_BLOCKED (a blocked start, or goal without RSR_REQUEST_NEAREST;
 * for agents an anchor whose square leaves the map or covers a blocked
 * cell), RSR_ERR_NOT_PREPROCESSED (a search the map has no structures
 * for), RSR_ERR_NO_PATH (not with RSR_REQUEST_NEAREST), RSR_ERR_BUDGET;
 * after any failure the path is empty. Thread-safe on a shared map with
 * one path per thread. @since 0.3
 */
rsr_status rsr_find_path_request(const rsr_map *map, const rsr_request *request, rsr_path *path);

/**
 * Finds an optimal path from (sx, sy) to (gx, gy) into @p path (replacing
 * its previous result) with RSR_ALGORITHM_AUTO, the fastest search for the
 * map. Errors:
 * RSR_ERR_OUT_OF_BOUNDS, RSR_ERR_BLOCKED, RSR_ERR_NO_PATH; after any
 * failure the path is empty. Thread-safe on a shared map with one path per
 * thread. @since 0.1
 */
rsr_status rsr_find_path(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                         rsr_path *path);

/**
 * As rsr_find_path with an explicit algorithm (for benchmarks and checks).
 * Also RSR_ERR_INVALID_ARGUMENT for an unknown algorithm and
 * RSR_ERR_NOT_PREPROCESSED for RSR on a map without structures. @since 0.1
 */
rsr_status rsr_find_path_with(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                              rsr_algorithm algorithm, rsr_path *path);

/**
 * Finds an optimal path from (sx, sy) towards (gx, gy), also when the goal
 * cannot be reached (rsr_find_path_request with RSR_REQUEST_NEAREST). The
 * start must be inside the map and free; the goal only inside the map (it
 * may be blocked, or in another component).
 *
 * When the goal is reachable this is rsr_find_path_with (the same search,
 * the same path) and *partial is 0. Otherwise the path leads, optimally,
 * to the reachable cell (one in the start's component, see
 * rsr_map_component) nearest to the goal: the smallest straight-line
 * (Euclidean) distance between cells, ties broken by the smaller path
 * cost, then by the smaller row, then the smaller column, so the answer
 * is the same on every run and machine for a given map, and *partial is 1.
 * rsr_path_points() then ends at that cell, not at the goal. The
 * candidates are found by scanning rings around the goal, outward until no
 * nearer cell can exist: cheap when a reachable cell is near the goal, up
 * to one pass over the map when the start's component is far from it.
 * Then one search per candidate at the nearest distance (usually one);
 * rsr_path_nodes_expanded counts all of them. For one-cell agents.
 *
 * @p partial may be NULL. Errors: RSR_ERR_INVALID_ARGUMENT (NULL map or
 * path, unknown algorithm), RSR_ERR_OUT_OF_BOUNDS (start or goal outside
 * the map), RSR_ERR_BLOCKED (a blocked start), RSR_ERR_NOT_PREPROCESSED;
 * never RSR_ERR_NO_PATH. After a failure the path is empty and *partial 0.
 * Thread-safe on a shared map with one path per thread. @since 0.2
 */
rsr_status rsr_find_path_nearest(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                                 rsr_algorithm algorithm, rsr_path *path, int *partial);

/**
 * As rsr_find_path for an agent of size @p agent_size, from anchor
 * (sx, sy) to anchor (gx, gy): an optimal path over the anchors usable by
 * that size (the size's own default search, chosen as RSR_ALGORITHM_AUTO
 * chooses for the map); its points are
 * anchors. Size 1 is rsr_find_path. Errors: RSR_ERR_INVALID_ARGUMENT (NULL
 * map or path, size out of range, or a size above 1 not enabled with
 * rsr_map_enable_agent_size), RSR_ERR_OUT_OF_BOUNDS (an anchor outside the
 * map), RSR_ERR_BLOCKED (an anchor whose square leaves the map or covers a
 * blocked cell; rsr_last_error() says which), RSR_ERR_NO_PATH. Thread-safe
 * on a shared map with one path per thread. @since 0.2
 */
rsr_status rsr_find_path_sized(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                               int agent_size, rsr_path *path);

/** @} */

/**
 * @defgroup paths Paths
 * @{
 *
 * What a query left in an ::rsr_path. The rsr_path_* accessors are for the
 * thread that owns the path, never during a query on it.
 */

/** Cells on the path, start and goal included; 0 after a failure or for NULL. @since 0.1 */
size_t rsr_path_size(const rsr_path *path);

/**
 * The path's cells, rsr_path_size() of them; NULL when empty. Owned by the
 * path and valid until its next query or destruction. @since 0.1
 */
const rsr_point *rsr_path_points(const rsr_path *path);

/** Cost of the path (1 per straight step, sqrt(2) per diagonal); 0 when empty. @since 0.1 */
double rsr_path_cost(const rsr_path *path);

/** Nodes the last query expanded (taken off the open list). @since 0.1 */
uint64_t rsr_path_nodes_expanded(const rsr_path *path);

/** Nodes the last query generated (pushed or improved on the open list). @since 0.1 */
uint64_t rsr_path_nodes_generated(const rsr_path *path);

/**
 * 1 when the last query on @p path answered with RSR_REQUEST_NEAREST's
 * nearest reachable cell because the goal could not be reached (the path
 * ends there, not at the goal); 0 otherwise, also after a failure and for
 * NULL. @since 0.3
 */
int rsr_path_partial(const rsr_path *path);

/**
 * Bytes @p path holds: its result and the search records and open lists it
 * keeps for reuse. They follow what its searches touched (RSR's nodes, the
 * region A* expanded), not the map's size, and stay allocated for later
 * queries until rsr_path_destroy. 0 for NULL. @since 0.2
 */
size_t rsr_path_memory_bytes(const rsr_path *path);

/*
 * Waypoints and smoothed paths are derived from the optimal grid path a
 * query left in an rsr_path, after the search: they do not search again.
 * The smoothed path is that grid path shortened by string pulling, not an
 * optimal any-angle path (a shorter any-angle path may exist). Both fill a
 * caller's buffer: they write at most @p capacity points to @p out and
 * return how many points there are, so a call with capacity 0 (out may
 * then be NULL) returns the size to allocate.
 */

/**
 * The waypoints of the path: its first and last cells and every cell
 * where the direction of the next step differs from that of the step
 * before. Consecutive waypoints are joined by a straight run of
 * identical steps. 0 for an empty path or NULL. Owner (path). @since 0.2
 */
size_t rsr_path_waypoints(const rsr_path *path, rsr_point *out, size_t capacity);

/**
 * An any-angle path by string pulling over the waypoints: from its first
 * cell, repeatedly the farthest later waypoint in line of sight, up to the
 * goal. Points are cell centres. A segment is in line of sight when every
 * cell whose interior it crosses is free and, where it passes exactly
 * through a cell corner, the two cells beside that corner are not both
 * blocked (it never squeezes diagonally between two blocked cells).
 * *length, when @p length is not NULL, receives its Euclidean length,
 * never more than rsr_path_cost(). @p map must be the map the path was
 * found on, unchanged since (else segments are checked against the map as
 * it is now, and may be fewer than promised). 0 (and length 0) for an
 * empty path, NULL path or NULL map. Shared (map), owner (path).
 * @since 0.2
 */
size_t rsr_path_smoothed(const rsr_map *map, const rsr_path *path, rsr_point *out, size_t capacity,
                         double *length);

/** @} */

/**
 * @defgroup batches Batches
 * @{
 */

/** One query of a batch: start and goal cells. Frozen layout. @since 0.1 */
typedef struct rsr_query {
    int32_t sx; /**< start column */
    int32_t sy; /**< start row */
    int32_t gx; /**< goal column */
    int32_t gy; /**< goal row */
} rsr_query;

/**
 * Answers the @p n requests of @p requests on @p map, spread over
 * @p threads worker threads (0: one per hardware thread), each with its
 * own scratch, each request answered as rsr_find_path_request would (its
 * own algorithm, agent size, flags and budget). Every request of the array
 * has the same size field (the array's stride). statuses[i] receives the
 * status of request i; costs[i], when @p costs is not NULL, its cost (0 on
 * failure); paths[i], when @p paths is not NULL and paths[i] is not NULL,
 * its full result. The paths must be distinct objects. Returns RSR_OK when
 * the batch ran (each request has its own status), or an error for bad
 * arguments (NULL map, requests or statuses with n > 0, a size field too
 * small or not the same throughout) or when threads could not be started.
 * Thread-safe like rsr_find_path: the map must not change during the call.
 * @since 0.3
 */
rsr_status rsr_find_paths_request(const rsr_map *map, const rsr_request *requests, size_t n,
                                  rsr_path *const *paths, double *costs, rsr_status *statuses,
                                  unsigned threads);

/**
 * Answers @p n queries on @p map, spread over @p threads worker threads (0:
 * one per hardware thread), each with its own scratch. statuses[i] receives
 * the status of query i (as rsr_find_path would return it); costs[i], when
 * @p costs is not NULL, its cost (0 on failure); paths[i], when @p paths is
 * not NULL and paths[i] is not NULL, its full result. The paths must be
 * distinct objects. Returns RSR_OK when the batch ran (each query has its
 * own status), or an error for bad arguments (NULL map, queries or statuses
 * with n > 0) or when threads could not be started. Thread-safe like
 * rsr_find_path: the map must not change during the call. @since 0.1
 */
rsr_status rsr_find_paths(const rsr_map *map, const rsr_query *queries, size_t n,
                          rsr_path *const *paths, double *costs, rsr_status *statuses,
                          unsigned threads);

/**
 * As rsr_find_paths for agents of size @p agent_size (see
 * rsr_find_path_sized): every query's start and goal are anchors, answered
 * as rsr_find_path_sized would. Size 1 is rsr_find_paths. Also
 * RSR_ERR_INVALID_ARGUMENT, for the whole batch, when @p agent_size is out
 * of range or not enabled with rsr_map_enable_agent_size. @since 0.2
 */
rsr_status rsr_find_paths_sized(const rsr_map *map, const rsr_query *queries, size_t n,
                                int agent_size, rsr_path *const *paths, double *costs,
                                rsr_status *statuses, unsigned threads);

/** @} */

/**
 * @defgroup slicing Time-sliced queries
 * @{
 *
 * A query spread over several frames: rsr_find_path_begin_request (or a
 * shorthand) starts it on a path object, each rsr_find_path_step advances
 * it by at most a given number of expansions and returns RSR_IN_PROGRESS
 * until it is done, and rsr_find_path_cancel drops it. The answer is the
 * one rsr_find_path_request gives for the same request (same search, same
 * path). The map must not change between the steps: every update,
 * rsr_preprocess that rebuilds and option change is noticed, and the next
 * step returns RSR_ERR_MAP_CHANGED (the search is then cancelled; begin
 * again) instead of a wrong path. The search state lives in the path: a
 * path runs one search at a time, and any other query on it cancels the
 * one under way. Every algorithm can be sliced; RSR_ALGORITHM_AUTO slices
 * the search rsr_find_path would run (RSR_MAP_STAT_DEFAULT_ALGORITHM).
 * Each step is a query for the threads rules: shared access to the map,
 * the path owned by the calling thread.
 */

/**
 * Begins a time-sliced answer to @p request into @p path, cancelling any
 * search under way on it. Returns RSR_IN_PROGRESS when it needs steps (the
 * path is empty meanwhile), or the final answer when none are needed
 * (start and goal equal, or in one empty rectangle; RSR_ERR_NO_PATH
 * between components without RSR_REQUEST_NEAREST), and every error of
 * rsr_find_path_request. Does no expansion; with RSR_REQUEST_NEAREST it
 * finds the candidate cells first (rsr_find_path_nearest). A step returns
 * RSR_ERR_BUDGET once the steps together spent the request's
 * max_expansions. @since 0.3
 */
rsr_status rsr_find_path_begin_request(const rsr_map *map, const rsr_request *request,
                                       rsr_path *path);

/**
 * Begins a time-sliced search from (sx, sy) to (gx, gy) into @p path,
 * cancelling any search under way on it: rsr_find_path_begin_request for
 * that start, goal and algorithm. Returns RSR_IN_PROGRESS when it
 * needs steps (the path is empty meanwhile), or the final answer when none
 * are needed: RSR_OK (start and goal equal, or in one empty rectangle),
 * RSR_ERR_NO_PATH between components, and every error of
 * rsr_find_path_with. Does no expansion. @since 0.2
 */
rsr_status rsr_find_path_begin(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                               rsr_algorithm algorithm, rsr_path *path);

/**
 * As rsr_find_path_begin for an agent of size @p agent_size, from anchor
 * (sx, sy) to anchor (gx, gy) (see rsr_find_path_sized): the steps then
 * search that size's view, and the answer is the one
 * rsr_find_path_sized gives when @p algorithm is RSR_ALGORITHM_AUTO. Size 1
 * is rsr_find_path_begin. Errors also those of rsr_find_path_sized. A step
 * returns RSR_ERR_MAP_CHANGED as well when the size was disabled, or
 * disabled and enabled again, since the search began. @since 0.2
 */
rsr_status rsr_find_path_begin_sized(const rsr_map *map, int32_t sx, int32_t sy, int32_t gx,
                                     int32_t gy, int agent_size, rsr_algorithm algorithm,
                                     rsr_path *path);

/**
 * Advances the search under way on @p path by at most @p max_expansions
 * expansions (nodes taken off the open list). Returns RSR_IN_PROGRESS
 * when it needs more steps (rsr_path_nodes_expanded counts those so far),
 * RSR_OK with the path filled, or RSR_ERR_NO_PATH; both end the search.
 * Errors: RSR_ERR_MAP_CHANGED when @p map is not the map the search
 * began on, as it was then (the search is cancelled);
 * RSR_ERR_INVALID_ARGUMENT for NULL, max_expansions 0, or no search
 * under way on the path. @since 0.2
 */
rsr_status rsr_find_path_step(const rsr_map *map, rsr_path *path, uint64_t max_expansions);

/**
 * As rsr_find_path_step, stopping also once about @p max_ns nanoseconds
 * (CLOCK_MONOTONIC) have passed since the call. The clock is read after
 * every 32 expansions, so a step that does not finish makes at least
 * min(max_expansions, 32) expansions (also with max_ns 0: every step
 * progresses) and overruns max_ns by at most the time of 32 expansions.
 * UINT64_MAX for @p max_ns means no time limit, UINT64_MAX for
 * @p max_expansions no expansion limit. The answer is the same, however
 * the steps are cut. Errors as rsr_find_path_step. @since 0.2
 */
rsr_status rsr_find_path_step_timed(const rsr_map *map, rsr_path *path, uint64_t max_expansions,
                                    uint64_t max_ns);

/**
 * Cancels the search under way on @p path, if any; the path is left empty.
 * NULL is fine. Owner (path). @since 0.2
 */
void rsr_find_path_cancel(rsr_path *path);

/** @} */

#ifdef __cplusplus
}
#endif

#endif /* RSR_H */
