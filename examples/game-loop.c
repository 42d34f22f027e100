/*
 * game-loop: librsr inside the loop of a game. Agents walk their paths one
 * cell per tick; a door (three cells across a passage) closes, and the
 * agents whose route it cuts re-plan around it or wait; when it opens again
 * every agent re-plans, since a shorter way may be back.
 *
 *   game-loop [MAP]     (default data/maps/arena2.map)
 *
 * The door is found on the map itself: a row or column of exactly three
 * free cells between two blocked ones, with free cells on both sides, that
 * the agents' first paths go through; on a map without such a doorway it
 * stands across the first agent's way.
 *
 * librsr 0.2 features on show: plans are time-sliced (a bounded number of
 * expansions per frame), a goal cut off by the door is known unreachable
 * at once from the connected components (no search), an agent so cut off
 * walks to the reachable cell nearest to its goal and waits there
 * (rsr_find_path_nearest), and each plan reports its waypoints.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <rsr.h>

#define AGENTS 4
#define DOOR_CELLS 3
#define CLOSE_TICK 10
#define OPEN_AFTER 40 /* ticks the door stays closed */
#define MAX_TICKS 5000
#define TRIES_PER_DOOR 200
#define NEAR_DOOR 30 /* agents start at most this far from the door */

typedef struct door {
    int32_t x, y, w, h; /* w x h is 3 x 1 or 1 x 3 */
} door;

typedef struct agent {
    rsr_point at, goal;
    rsr_point *route; /* own copy of the plan: the rsr_path is reused by every agent */
    size_t len, next; /* route[next] is the cell of the next step */
    size_t waypoints; /* turns of the plan, ends included: what a steering layer would follow */
    int waiting;      /* no way to the goal for now */
    int partial;      /* the route ends at the reachable cell nearest to the goal */
    int arrived;
    double walked;
} agent;

static int report(const char *what, rsr_status st) {
    fprintf(stderr, "game-loop: %s: %s (%s)\n", what, rsr_status_string(st), rsr_last_error());
    return 1;
}

static int is_free(const rsr_map *m, int32_t x, int32_t y) { return !rsr_map_is_blocked(m, x, y); }

/* The rule of rsr.h: one step to a free neighbour, a diagonal only when
 * both orthogonal cells are free too. Returns 0 for an illegal step. */
static int step_ok(const rsr_map *m, rsr_point a, rsr_point b) {
    const int32_t dx = b.x - a.x, dy = b.y - a.y;
    if (dx < -1 || dx > 1 || dy < -1 || dy > 1 || !is_free(m, b.x, b.y)) return 0;
    if (dx && dy)
        return rsr_map_neighborhood(m) == RSR_NEIGHBORHOOD_8 && is_free(m, a.x + dx, a.y) &&
               is_free(m, a.x, a.y + dy);
    return 1;
}

static double step_cost(rsr_point a, rsr_point b) {
    return a.x != b.x && a.y != b.y ? 1.4142135623730951 : 1.0;
}

/* Whether the rest of the agent's route is still walkable on the map now. */
static int route_blocked(const rsr_map *m, const agent *a) {
    rsr_point from = a->at;
    for (size_t i = a->next; i < a->len; from = a->route[i++])
        if (!step_ok(m, from, a->route[i])) return 1;
    return 0;
}

static int in_door(const door *d, rsr_point p) {
    return p.x >= d->x && p.x < d->x + d->w && p.y >= d->y && p.y < d->y + d->h;
}

/* Expansions a plan may use per frame: a long search is spread over
 * several frames (time slicing) instead of stalling one. */
#define EXPANSIONS_PER_FRAME 200

static long frames_planning; /* frames spent in sliced searches, for the summary */

/* Plans from the agent's cell to its goal. A goal in another component
 * (behind the closed door) is known at once, with no search: the agent then
 * heads for the reachable cell nearest to its goal (one nearest-goal query)
 * and waits there; otherwise the search runs EXPANSIONS_PER_FRAME at a time.
 * (Here the frames of one plan follow each other; a game would do its other
 * work between the steps, with the map unchanged meanwhile, or get
 * RSR_ERR_MAP_CHANGED and begin again.) */
static rsr_status plan(const rsr_map *m, rsr_path *path, agent *a) {
    a->len = a->next = 0;
    a->partial = !rsr_map_connected(m, a->at.x, a->at.y, a->goal.x, a->goal.y);
    rsr_status st;
    if (a->partial) {
        st = rsr_find_path_nearest(m, a->at.x, a->at.y, a->goal.x, a->goal.y, RSR_ALGORITHM_AUTO,
                                   path, NULL);
    } else {
        st = rsr_find_path_begin(m, a->at.x, a->at.y, a->goal.x, a->goal.y, RSR_ALGORITHM_AUTO,
                                 path);
        while (st == RSR_IN_PROGRESS) {
            st = rsr_find_path_step(m, path, EXPANSIONS_PER_FRAME);
            ++frames_planning;
        }
    }
    /* Already as near as it gets: nothing to walk. */
    a->waiting = st == RSR_ERR_NO_PATH || (st == RSR_OK && a->partial && rsr_path_size(path) < 2);
    if (st != RSR_OK) return st == RSR_ERR_NO_PATH ? RSR_OK : st;
    if (a->waiting) return RSR_OK;
    a->waypoints = rsr_path_waypoints(path, NULL, 0);
    const size_t n = rsr_path_size(path);
    rsr_point *copy = realloc(a->route, n * sizeof *copy);
    if (!copy) return RSR_ERR_OUT_OF_MEMORY;
    memcpy(copy, rsr_path_points(path), n * sizeof *copy);
    a->route = copy;
    a->len = n;
    a->next = 1;
    return RSR_OK;
}

static uint32_t next_random(uint32_t *state) {
    *state = *state * 1664525u + 1013904223u;
    return *state >> 8;
}

/* A random free cell within @radius of (cx, cy) (clipped to the map). */
static rsr_point random_free_near(const rsr_map *m, int32_t cx, int32_t cy, int32_t radius,
                                  uint32_t *state) {
    const int32_t x0 = cx - radius < 0 ? 0 : cx - radius, y0 = cy - radius < 0 ? 0 : cy - radius;
    const int32_t x1 = cx + radius >= rsr_map_width(m) ? rsr_map_width(m) - 1 : cx + radius;
    const int32_t y1 = cy + radius >= rsr_map_height(m) ? rsr_map_height(m) - 1 : cy + radius;
    rsr_point p = {cx, cy};
    for (int i = 0; i < 100000; ++i) {
        p.x = x0 + (int32_t)(next_random(state) % (uint32_t)(x1 - x0 + 1));
        p.y = y0 + (int32_t)(next_random(state) % (uint32_t)(y1 - y0 + 1));
        if (is_free(m, p.x, p.y)) break;
    }
    return p;
}

static rsr_point random_free(const rsr_map *m, uint32_t *state) {
    const int32_t w = rsr_map_width(m), h = rsr_map_height(m);
    return random_free_near(m, w / 2, h / 2, w > h ? w : h, state);
}

/* A doorway at (x, y) along (dx, dy): three free cells, blocked cells just
 * before and after them, free cells on both sides of each. */
static int doorway_at(const rsr_map *m, int32_t x, int32_t y, int32_t dx, int32_t dy) {
    if (is_free(m, x - dx, y - dy) || is_free(m, x + DOOR_CELLS * dx, y + DOOR_CELLS * dy))
        return 0;
    for (int32_t i = 0; i < DOOR_CELLS; ++i) {
        const int32_t cx = x + i * dx, cy = y + i * dy;
        if (!is_free(m, cx, cy) || !is_free(m, cx - dy, cy - dx) || !is_free(m, cx + dy, cy + dx))
            return 0;
    }
    return 1;
}

/* Fills agents[] with trips that walk through @d after CLOSE_TICK (each
 * starts near the door, goes anywhere), at least two of them, the rest
 * random trips. Returns 0 when @d does not get two. */
static int agents_through(const rsr_map *m, rsr_path *path, const door *d, agent *agents,
                          uint32_t *rng) {
    int found = 0;
    for (int t = 0; t < TRIES_PER_DOOR && found < AGENTS; ++t) {
        agent *a = &agents[found];
        a->at = random_free_near(m, d->x, d->y, NEAR_DOOR, rng);
        a->goal = random_free(m, rng);
        if (in_door(d, a->at) || in_door(d, a->goal) || plan(m, path, a) != RSR_OK || a->waiting ||
            a->partial)
            continue;
        for (size_t i = CLOSE_TICK + 5; i < a->len; ++i)
            if (in_door(d, a->route[i])) {
                ++found;
                break;
            }
    }
    for (; found >= 2 && found < AGENTS; ++found) {
        agent *a = &agents[found];
        a->at = random_free(m, rng);
        a->goal = random_free(m, rng);
        if (plan(m, path, a) != RSR_OK) return 0;
    }
    return found == AGENTS;
}

/* Scans the map for a doorway that AGENTS random trips go through. */
static int find_door(const rsr_map *m, rsr_path *path, door *d, agent *agents) {
    uint32_t rng = 12345;
    for (int32_t y = 1; y < rsr_map_height(m) - 1; ++y)
        for (int32_t x = 1; x < rsr_map_width(m) - 1; ++x)
            for (int vertical = 0; vertical < 2; ++vertical) {
                if (!doorway_at(m, x, y, !vertical, vertical)) continue;
                d->x = x, d->y = y, d->w = vertical ? 1 : DOOR_CELLS,
                d->h = vertical ? DOOR_CELLS : 1;
                if (agents_through(m, path, d, agents, &rng)) return 1;
            }
    return 0;
}

/* Fallback for maps without a doorway: a door across agent @a's route, a
 * few steps after CLOSE_TICK, square to its direction there. */
static int door_on_route(const rsr_map *m, const agent *a, door *d) {
    for (size_t k = CLOSE_TICK + 5; k + 1 < a->len; ++k) {
        const rsr_point p = a->route[k], q = a->route[k + 1];
        const int vertical = q.y == p.y; /* walking along a row: the door is a column */
        d->x = p.x - (vertical ? 0 : 1), d->y = p.y - (vertical ? 1 : 0);
        d->w = vertical ? 1 : DOOR_CELLS, d->h = vertical ? DOOR_CELLS : 1;
        int ok = !in_door(d, a->goal);
        for (int32_t i = 0; i < DOOR_CELLS && ok; ++i)
            ok = is_free(m, d->x + (vertical ? 0 : i), d->y + (vertical ? i : 0));
        if (ok) return 1;
    }
    return 0;
}

static int door_occupied(const door *d, const agent *agents) {
    for (int i = 0; i < AGENTS; ++i)
        if (in_door(d, agents[i].at)) return 1;
    return 0;
}

static void print_plan(int tick, int i, const agent *a, const char *why) {
    if (a->waiting)
        printf("tick %4d: agent %d %s: no way to (%d, %d), waits\n", tick, i, why, (int)a->goal.x,
               (int)a->goal.y);
    else if (a->partial)
        printf("tick %4d: agent %d %s: no way to (%d, %d), walks %zu cells to (%d, %d), the "
               "nearest cell it can reach\n",
               tick, i, why, (int)a->goal.x, (int)a->goal.y, a->len - 1,
               (int)a->route[a->len - 1].x, (int)a->route[a->len - 1].y);
    else
        printf("tick %4d: agent %d %s: %zu cells to go, %zu waypoints\n", tick, i, why, a->len - 1,
               a->waypoints);
}

/* Closes the door with one region update; re-plans the agents it cuts off. */
static rsr_status close_door(rsr_map *m, rsr_path *path, const door *d, agent *agents, int tick,
                             int *replans) {
    const uint8_t solid[DOOR_CELLS] = {1, 1, 1};
    rsr_status st = rsr_update_region(m, d->x, d->y, d->w, d->h, solid);
    if (st != RSR_OK) return st;
    printf("tick %4d: door closes (%d, %d) %dx%d\n", tick, (int)d->x, (int)d->y, (int)d->w,
           (int)d->h);
    for (int i = 0; i < AGENTS && st == RSR_OK; ++i) {
        agent *a = &agents[i];
        if (a->arrived || a->waiting || !route_blocked(m, a)) continue;
        if ((st = plan(m, path, a)) == RSR_OK) print_plan(tick, i, a, "is cut off, re-plans");
        ++*replans;
    }
    return st;
}

/* Opens the door cell by cell; every agent re-plans, a shorter way may be back. */
static rsr_status open_door(rsr_map *m, rsr_path *path, const door *d, agent *agents, int tick,
                            int *replans) {
    rsr_status st = RSR_OK;
    for (int32_t i = 0; i < DOOR_CELLS && st == RSR_OK; ++i)
        st = rsr_update_cell(m, d->x + (d->w > 1 ? i : 0), d->y + (d->h > 1 ? i : 0), 0);
    if (st != RSR_OK) return st;
    printf("tick %4d: door opens\n", tick);
    for (int i = 0; i < AGENTS && st == RSR_OK; ++i) {
        agent *a = &agents[i];
        if (a->arrived) continue;
        const size_t before = a->waiting ? 0 : a->len - a->next;
        if ((st = plan(m, path, a)) == RSR_OK && a->len - 1 != before)
            print_plan(tick, i, a, "re-plans through the door");
        ++*replans;
    }
    return st;
}

/* Moves every walking agent one cell. Returns 0 on an illegal step (a bug). */
static int walk(const rsr_map *m, agent *agents, int tick, int *arrived) {
    for (int i = 0; i < AGENTS; ++i) {
        agent *a = &agents[i];
        if (a->arrived || a->waiting) continue;
        const rsr_point to = a->route[a->next++];
        if (!step_ok(m, a->at, to)) {
            fprintf(stderr, "game-loop: agent %d stepped illegally to (%d, %d)\n", i, (int)to.x,
                    (int)to.y);
            return 0;
        }
        a->walked += step_cost(a->at, to);
        a->at = to;
        if (a->next == a->len && a->partial) {
            a->waiting = 1; /* as near as it gets while the door is shut */
            printf("tick %4d: agent %d waits at (%d, %d)\n", tick, i, (int)to.x, (int)to.y);
        } else if (a->next == a->len) {
            a->arrived = 1;
            ++*arrived;
            printf("tick %4d: agent %d arrives at (%d, %d) after %.2f\n", tick, i, (int)to.x,
                   (int)to.y, a->walked);
        }
    }
    return 1;
}

static int run(rsr_map *m, rsr_path *path, agent *agents, const door *d) {
    int arrived = 0, replans = 0, closed = 0, tick = 1, closed_at = 0;
    for (; tick <= MAX_TICKS && arrived < AGENTS; ++tick) {
        rsr_status st = RSR_OK;
        /* A door never closes on an agent standing in it: it tries again next tick. */
        if (d && !closed && !closed_at && tick >= CLOSE_TICK && !door_occupied(d, agents)) {
            st = close_door(m, path, d, agents, tick, &replans);
            closed = 1, closed_at = tick;
        } else if (d && closed && tick == closed_at + OPEN_AFTER) {
            st = open_door(m, path, d, agents, tick, &replans);
            closed = 0;
        }
        if (st != RSR_OK) return report("door", st);
        if (!walk(m, agents, tick, &arrived)) return 1;
    }
    printf("%d of %d agents arrived in %d ticks, %d re-plans, %ld planning frames of at most %d "
           "expansions\n",
           arrived, AGENTS, tick - 1, replans, frames_planning, EXPANSIONS_PER_FRAME);
    return 0;
}

int main(int argc, char **argv) {
    const char *file = argc > 1 ? argv[1] : "data/maps/arena2.map";
    rsr_map *map = NULL;
    rsr_path *path = NULL;
    agent agents[AGENTS];
    door d;
    int rc = 1;
    memset(agents, 0, sizeof agents);
    rsr_status st = rsr_map_load(file, RSR_NEIGHBORHOOD_8, &map);
    if (st == RSR_OK) st = rsr_preprocess(map);
    if (st == RSR_OK) st = rsr_path_create(&path);
    if (st != RSR_OK) {
        report(file, st);
    } else {
        int has_door = find_door(map, path, &d, agents);
        if (!has_door) {
            uint32_t rng = 1;
            for (int i = 0; i < AGENTS && st == RSR_OK; ++i) {
                agents[i].at = random_free(map, &rng);
                agents[i].goal = random_free(map, &rng);
                st = plan(map, path, &agents[i]);
            }
            has_door = st == RSR_OK && door_on_route(map, &agents[0], &d);
            printf("%s: no doorway that trips go through; %s\n", file,
                   has_door ? "the door stands in agent 0's way" : "agents walk without a door");
        }
        /* The last agent is sent to the doorway itself. While the door is
         * shut its goal is a blocked cell: it walks to the reachable cell
         * nearest to it (rsr_find_path_nearest) and waits there. (Not when
         * it would arrive before the door closes: it would stand in it.) */
        if (has_door && st == RSR_OK) {
            agent *a = &agents[AGENTS - 1];
            const rsr_point goal = a->goal;
            a->goal.x = d.x + (d.w > 1), a->goal.y = d.y + (d.h > 1);
            st = plan(map, path, a);
            if (st == RSR_OK && (a->waiting || a->partial || a->len <= CLOSE_TICK + 5)) {
                a->goal = goal;
                st = plan(map, path, a);
            }
        }
        for (int i = 0; i < AGENTS; ++i)
            printf("agent %d: (%d, %d) -> (%d, %d)\n", i, (int)agents[i].at.x, (int)agents[i].at.y,
                   (int)agents[i].goal.x, (int)agents[i].goal.y);
        rc = st == RSR_OK ? run(map, path, agents, has_door ? &d : NULL) : report("plan", st);
    }
    for (int i = 0; i < AGENTS; ++i) free(agents[i].route);
    rsr_path_destroy(path);
    rsr_map_destroy(map);
    return rc;
}
