/* naive_quickhull: a deliberately naive 3-D QuickHull, instrumented with src/emit/hullscope_emit.h.
 *
 *   naive_quickhull POINTS.txt OUT.jsonl
 *
 * It is the hull code that hullscope's own builder is not: float arithmetic, triangles only (no
 * face merging), a fixed tolerance TOL_ULPS float ulps of the largest coordinate, every face
 * tested for visibility (no walk), and coplanar points simply dropped as interior. It is right
 * on easy input (a random ball) and goes wrong on lattices and thin slabs, where rounding in
 * float decides which of two coplanar triangles sees a point; its stream records what it did, so
 * that `hullscope check` can name the first broken step (tests/naive_hull/test_naive_hull.sh).
 *
 * POINTS.txt is one "x y z" a line ('#' comments and blank lines skipped), or the qhull/rbox form
 * that `hullscope gen` writes (the dimension 3, the count, then the points). Exit codes follow
 * hullscope's: 2 bad usage, 3 unreadable or malformed input, 4 no hull (fewer than 4 points, or
 * flat within the tolerance), 1 the stream could not be written.
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hullscope_emit.h"

/* Points within this many float ulps of the largest coordinate count as on a plane. */
#ifndef TOL_ULPS
#define TOL_ULPS 1.0f
#endif

enum { EXIT_FAILED = 1, EXIT_USAGE = 2, EXIT_BAD_INPUT = 3, EXIT_NO_HULL = 4 };

typedef struct {
    float x, y, z;
} vec3f;

static vec3f sub(vec3f a, vec3f b) { vec3f r = {a.x - b.x, a.y - b.y, a.z - b.z}; return r; }
static float dot(vec3f a, vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec3f cross(vec3f a, vec3f b) {
    vec3f r = {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    return r;
}

typedef struct {
    int v[3];      /* counter-clockwise from outside */
    vec3f normal;  /* unit, or zero for a triangle of no area */
    float offset;
    int live;
} face;

/* A growable array of ints or doubles, for the events' lists. */
typedef struct {
    int* at;
    size_t size, cap;
} int_list;
typedef struct {
    double* at;
    size_t size, cap;
} double_list;

static void* grow(void* data, size_t* cap, size_t need, size_t item) {
    if (need <= *cap) return data;
    size_t cap2 = *cap ? *cap : 16;
    while (cap2 < need) cap2 *= 2;
    void* more = realloc(data, cap2 * item);
    if (!more) {
        fprintf(stderr, "naive_quickhull: out of memory\n");
        exit(EXIT_FAILED);
    }
    *cap = cap2;
    return more;
}
static void push_int(int_list* l, int v) {
    l->at = grow(l->at, &l->cap, l->size + 1, sizeof *l->at);
    l->at[l->size++] = v;
}
static void push_double(double_list* l, double v) {
    l->at = grow(l->at, &l->cap, l->size + 1, sizeof *l->at);
    l->at[l->size++] = v;
}

typedef struct {
    size_t count;
    double* input;   /* x y z each, as read: the stream's header */
    vec3f* p;        /* the same in float: all the arithmetic */
    int* status;     /* hse_point_status */
    int* owner;      /* ASSIGNED: the face whose conflict list holds the point */
    face* faces;     /* ids are indices, never reused */
    size_t face_count, face_cap;
    float tol;
    hse_writer w;
} hull;

/* ---- input ---------------------------------------------------------------------------------- */

static int bad_input(const char* path, int line, const char* what) {
    fprintf(stderr, "naive_quickhull: %s:%d: %s\n", path, line, what);
    return EXIT_BAD_INPUT;
}

/* The numbers of one line (at most 4), or -1 when something else is on it. */
static int parse_numbers(const char* line, double* out) {
    int n = 0;
    const char* s = line;
    for (;;) {
        char* end;
        while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') ++s;
        if (*s == '\0' || *s == '#') return n;
        if (n == 4) return -1;
        errno = 0;
        out[n] = strtod(s, &end);
        if (end == s || errno == ERANGE || !isfinite(out[n])) return -1;
        if (*end && *end != ' ' && *end != '\t' && *end != '\r' && *end != '\n' && *end != '#') return -1;
        ++n;
        s = end;
    }
}

/* Reads the points into h->input (count x 3); 0, or an exit code after saying what is wrong. */
static int read_points(const char* path, hull* h) {
    FILE* f = fopen(path, "r");
    char line[4096];
    int number = 0, announced = -1, rbox_header = 0;
    size_t cap = 0;
    if (!f) {
        fprintf(stderr, "naive_quickhull: cannot open %s: %s\n", path, strerror(errno));
        return EXIT_BAD_INPUT;
    }
    while (fgets(line, sizeof line, f)) {
        double v[4];
        int n;
        ++number;
        if (!strchr(line, '\n') && !feof(f)) return fclose(f), bad_input(path, number, "a line longer than 4095 bytes");
        n = parse_numbers(line, v);
        if (number == 1 && h->count == 0 && n != 3) {
            /* qhull/rbox: "3 [comment]", then the count. */
            char* end;
            const long dim = strtol(line, &end, 10);
            if (end == line || dim != 3)
                return fclose(f), bad_input(path, number, "expected \"x y z\", or the dimension 3 of a qhull/rbox file");
            rbox_header = 1;
            continue;
        }
        if (n == 0) continue;
        if (rbox_header && announced < 0) {
            if (n != 1 || v[0] < 0 || v[0] != floor(v[0]) || v[0] > 1e8)
                return fclose(f), bad_input(path, number, "expected the point count of a qhull/rbox file");
            announced = (int)v[0];
            continue;
        }
        if (n != 3) return fclose(f), bad_input(path, number, "expected three finite numbers \"x y z\"");
        h->input = grow(h->input, &cap, 3 * (h->count + 1), sizeof *h->input);
        memcpy(h->input + 3 * h->count, v, sizeof(double) * 3);
        ++h->count;
    }
    if (ferror(f)) {
        fprintf(stderr, "naive_quickhull: cannot read %s: %s\n", path, strerror(errno));
        fclose(f);
        return EXIT_BAD_INPUT;
    }
    fclose(f);
    if (announced >= 0 && (size_t)announced != h->count) {
        fprintf(stderr, "naive_quickhull: %s: the header announces %d points, the file has %zu\n", path, announced,
                h->count);
        return EXIT_BAD_INPUT;
    }
    return 0;
}

/* ---- geometry, in float ------------------------------------------------------------------------ */

static float distance(const hull* h, int f, int p) {
    return dot(h->faces[f].normal, h->p[p]) - h->faces[f].offset;
}

static int new_face(hull* h, int a, int b, int c) {
    face* f;
    vec3f n;
    float len;
    h->faces = grow(h->faces, &h->face_cap, h->face_count + 1, sizeof *h->faces);
    f = &h->faces[h->face_count];
    f->v[0] = a, f->v[1] = b, f->v[2] = c;
    n = cross(sub(h->p[b], h->p[a]), sub(h->p[c], h->p[a]));
    len = sqrtf(dot(n, n));
    if (len > 0) n.x /= len, n.y /= len, n.z /= len;
    f->normal = n;
    f->offset = dot(n, h->p[a]);
    f->live = 1;
    return (int)h->face_count++;
}

/* The faces' polygons and planes, as the stream gives them. */
static void emit_created(hull* h, int first, int count) {
    int_list ids = {0}, sizes = {0}, vertices = {0};
    double_list planes = {0};
    int f, i;
    for (f = first; f < first + count; ++f) {
        const face* x = &h->faces[f];
        push_int(&ids, f);
        push_int(&sizes, 3);
        for (i = 0; i < 3; ++i) push_int(&vertices, x->v[i]);
        push_double(&planes, x->normal.x);
        push_double(&planes, x->normal.y);
        push_double(&planes, x->normal.z);
        push_double(&planes, x->offset);
    }
    hse_faces_created(&h->w, ids.size, ids.at, sizes.at, vertices.at, planes.at);
    free(ids.at), free(sizes.at), free(vertices.at), free(planes.at);
}

static void move_points(hull* h, hse_point_status status, const int_list* points, const int_list* faces) {
    size_t i;
    if (points->size == 0) return;
    for (i = 0; i < points->size; ++i) {
        h->status[points->at[i]] = (int)status;
        h->owner[points->at[i]] = faces ? faces->at[i] : -1;
    }
    hse_points_moved(&h->w, status, points->size, points->at, faces ? faces->at : NULL);
}

/* Each point of `points` goes to the first of faces first .. first+count-1 it is above by more
 * than the tolerance, else it is dropped as interior (on a face within the tolerance included). */
static void assign(hull* h, const int_list* points, int first, int count) {
    int_list assigned = {0}, to = {0}, interior = {0};
    size_t i;
    int f;
    for (i = 0; i < points->size; ++i) {
        const int p = points->at[i];
        for (f = first; f < first + count; ++f)
            if (distance(h, f, p) > h->tol) break;
        if (f < first + count) push_int(&assigned, p), push_int(&to, f);
        else push_int(&interior, p);
    }
    move_points(h, HSE_POINT_ASSIGNED, &assigned, &to);
    move_points(h, HSE_POINT_INTERIOR, &interior, NULL);
    free(assigned.at), free(to.at), free(interior.at);
}

/* ---- the simplex ------------------------------------------------------------------------------- */

/* The four corners: the extremes of the widest axis, the point farthest from their line, the
 * point farthest from that plane; 0, or EXIT_NO_HULL when the input is flat. */
static int simplex(hull* h, int corner[4]) {
    int axis, i, best_axis = 0, lo = 0, hi = 0;
    float widest = -1, line_d = -1, plane_d = -1, pair_d;
    vec3f n;
    for (axis = 0; axis < 3; ++axis) {
        int a = 0, b = 0;
        for (i = 1; i < (int)h->count; ++i) {
            const float* c = &h->p[i].x;
            if (c[axis] < (&h->p[a].x)[axis]) a = i;
            if (c[axis] > (&h->p[b].x)[axis]) b = i;
        }
        if ((&h->p[b].x)[axis] - (&h->p[a].x)[axis] > widest)
            widest = (&h->p[b].x)[axis] - (&h->p[a].x)[axis], best_axis = axis, lo = a, hi = b;
    }
    (void)best_axis;
    corner[0] = lo, corner[1] = hi, corner[2] = -1, corner[3] = -1;
    {
        const vec3f ab = sub(h->p[hi], h->p[lo]);
        pair_d = sqrtf(dot(ab, ab));
        for (i = 0; i < (int)h->count; ++i) {
            const vec3f c = cross(ab, sub(h->p[i], h->p[lo]));
            const float d = pair_d > 0 ? sqrtf(dot(c, c)) / pair_d : 0;
            if (d > line_d) line_d = d, corner[2] = i;
        }
        n = cross(ab, sub(h->p[corner[2]], h->p[lo]));
    }
    {
        const float len = sqrtf(dot(n, n));
        if (len > 0) n.x /= len, n.y /= len, n.z /= len;
        for (i = 0; i < (int)h->count; ++i) {
            const float d = fabsf(dot(n, sub(h->p[i], h->p[lo])));
            if (d > plane_d) plane_d = d, corner[3] = i;
        }
    }
    hse_simplex_search(&h->w, 4, corner, pair_d, line_d, plane_d, h->tol);
    if (!(plane_d > h->tol)) {
        fprintf(stderr, "naive_quickhull: the points are flat within the tolerance %g; this 3-D hull needs a "
                        "full-dimensional input\n", (double)h->tol);
        return EXIT_NO_HULL;
    }
    return 0;
}

/* The setup stage: the simplex, its faces outward, its corners and the first sorting of points. */
static int setup(hull* h) {
    static const int sides[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
    int corner[4], i, s, status;
    int_list corners = {0}, rest = {0};
    hse_stage(&h->w, HSE_STAGE_SETUP, 0, "setup");
    if ((status = simplex(h, corner)) != 0) return status;
    hse_dimension(&h->w, 3, 3, HSE_FALLBACK_NONE, h->tol, -1, NULL);
    for (s = 0; s < 4; ++s) {
        const int opposite = corner[6 - sides[s][0] - sides[s][1] - sides[s][2]];
        int a = corner[sides[s][0]], b = corner[sides[s][1]], c = corner[sides[s][2]];
        const int f = new_face(h, a, b, c);
        if (distance(h, f, opposite) > 0) {  /* facing inward: the other way round */
            --h->face_count;
            new_face(h, a, c, b);
        }
    }
    emit_created(h, 0, 4);
    for (i = 0; i < 4; ++i) push_int(&corners, corner[i]);
    move_points(h, HSE_POINT_VERTEX, &corners, NULL);
    for (i = 0; i < (int)h->count; ++i)
        if (h->status[i] != HSE_POINT_VERTEX) push_int(&rest, i);
    assign(h, &rest, 0, 4);
    free(corners.at), free(rest.at);
    return 0;
}

/* ---- an iteration ------------------------------------------------------------------------------ */

/* The oldest face with points outside it, and its farthest point; -1 when no point is left. */
static int extreme_point(const hull* h, float* how_far) {
    int p, oldest = -1, best = -1;
    *how_far = 0;
    for (p = 0; p < (int)h->count; ++p)
        if (h->status[p] == HSE_POINT_ASSIGNED && (oldest < 0 || h->owner[p] < oldest)) oldest = h->owner[p];
    for (p = 0; p < (int)h->count; ++p)
        if (h->status[p] == HSE_POINT_ASSIGNED && h->owner[p] == oldest) {
            const float d = distance(h, oldest, p);
            if (best < 0 || d > *how_far) best = p, *how_far = d;
        }
    return best;
}

/* The live face holding the directed edge a -> b, or -1. */
static int face_with_edge(const hull* h, int a, int b) {
    size_t f;
    int i;
    for (f = 0; f < h->face_count; ++f)
        if (h->faces[f].live)
            for (i = 0; i < 3; ++i)
                if (h->faces[f].v[i] == a && h->faces[f].v[(i + 1) % 3] == b) return (int)f;
    return -1;
}

static int is_in(const int_list* l, int v) {
    size_t i;
    for (i = 0; i < l->size; ++i)
        if (l->at[i] == v) return 1;
    return 0;
}

/* The faces that see `apex` by more than the tolerance, found by a walk from `start` across
 * edges (faces that see it but are not reached stay); 0 when an edge has no face across. */
static int visible_faces(const hull* h, int start, int apex, int_list* visible, double_list* distances) {
    size_t next;
    int k;
    push_int(visible, start);
    push_double(distances, distance(h, start, apex));
    for (next = 0; next < visible->size; ++next) {
        const face* f = &h->faces[visible->at[next]];
        for (k = 0; k < 3; ++k) {
            const int across = face_with_edge(h, f->v[(k + 1) % 3], f->v[k]);
            if (across < 0) return 0;
            if (!is_in(visible, across) && distance(h, across, apex) > h->tol)
                push_int(visible, across), push_double(distances, distance(h, across, apex));
        }
    }
    return 1;
}

/* The horizon: every edge of a visible face whose neighbour does not see `apex`, put in loops by
 * following each edge's head to the next edge's tail (one loop when the visible faces are a disc;
 * this hull never checks that they are). */
static size_t horizon(const hull* h, const int_list* visible, int apex, hse_horizon_edge** out) {
    hse_horizon_edge* edges = NULL;
    size_t count = 0, cap = 0, i, j;
    for (i = 0; i < visible->size; ++i) {
        const face* f = &h->faces[visible->at[i]];
        int k;
        for (k = 0; k < 3; ++k) {
            const int a = f->v[k], b = f->v[(k + 1) % 3];
            const int across = face_with_edge(h, b, a);  /* one: visible_faces found them all */
            if (is_in(visible, across)) continue;
            edges = grow(edges, &cap, count + 1, sizeof *edges);
            edges[count].tail = a, edges[count].head = b;
            edges[count].inside = visible->at[i], edges[count].outside = across;
            edges[count].outside_distance = distance(h, across, apex);
            ++count;
        }
    }
    for (i = 0; i + 1 < count; ++i)
        for (j = i + 1; j < count; ++j)
            if (edges[j].tail == edges[i].head) {
                const hse_horizon_edge t = edges[i + 1];
                edges[i + 1] = edges[j], edges[j] = t;
                break;
            }
    *out = edges;
    return count;
}

/* The points that lose their place when the visible faces go: their conflict lists, and the
 * vertices no live face holds any more. */
static void orphans(const hull* h, const int_list* visible, int apex, int_list* assigned, int_list* dropped) {
    size_t i, f;
    int k;
    for (i = 0; i < h->count; ++i)
        if (h->status[i] == HSE_POINT_ASSIGNED && (int)i != apex && is_in(visible, h->owner[i]))
            push_int(assigned, (int)i);
    for (i = 0; i < visible->size; ++i)
        for (k = 0; k < 3; ++k) {
            const int v = h->faces[visible->at[i]].v[k];
            int used = 0;
            for (f = 0; f < h->face_count && !used; ++f)
                used = h->faces[f].live && (h->faces[f].v[0] == v || h->faces[f].v[1] == v || h->faces[f].v[2] == v);
            if (!used && !is_in(dropped, v)) push_int(dropped, v);
        }
}

/* One iteration: 0 when it added a point, 1 when no point is left outside, -1 when the hull is
 * broken beyond going on. */
static int iteration(hull* h, int number) {
    char label[48];
    float how_far;
    const int apex = extreme_point(h, &how_far);
    int_list visible = {0}, apex_list = {0}, orphaned = {0}, dropped = {0};
    double_list distances = {0};
    hse_horizon_edge* edges;
    size_t count, i;
    int first;
    if (apex < 0) return 1;
    snprintf(label, sizeof label, "iteration %d: add point %d", number, apex);
    hse_stage(&h->w, HSE_STAGE_ITERATION, number, label);
    hse_extreme_point(&h->w, h->owner[apex], apex, how_far);
    if (!visible_faces(h, h->owner[apex], apex, &visible, &distances)) {
        fprintf(stderr, "naive_quickhull: iteration %d: a face has an edge with no face across it; the hull is "
                        "no longer closed, and this naive hull stops\n", number);
        free(visible.at), free(distances.at);
        return -1;
    }
    hse_visible_faces(&h->w, visible.size, visible.at, distances.at);
    count = horizon(h, &visible, apex, &edges);
    hse_horizon(&h->w, count, edges);
    for (i = 0; i < visible.size; ++i) h->faces[visible.at[i]].live = 0;
    hse_faces_deleted(&h->w, visible.size, visible.at, -1);
    first = (int)h->face_count;
    for (i = 0; i < count; ++i) new_face(h, edges[i].tail, edges[i].head, apex);
    emit_created(h, first, (int)count);
    push_int(&apex_list, apex);
    move_points(h, HSE_POINT_VERTEX, &apex_list, NULL);
    orphans(h, &visible, apex, &orphaned, &dropped);
    assign(h, &orphaned, first, (int)count);
    move_points(h, HSE_POINT_INTERIOR, &dropped, NULL);
    free(visible.at), free(apex_list.at), free(orphaned.at), free(dropped.at), free(distances.at), free(edges);
    return 0;
}

static void finish(hull* h, int iterations) {
    int vertices = 0, faces = 0;
    size_t i;
    for (i = 0; i < h->count; ++i) vertices += h->status[i] == HSE_POINT_VERTEX;
    for (i = 0; i < h->face_count; ++i) faces += h->faces[i].live;
    hse_stage(&h->w, HSE_STAGE_FINISH, iterations, "finish");
    hse_done(&h->w, iterations, vertices, faces, faces * 3 / 2, 0, 0, h->tol);
}

/* ---- the command ------------------------------------------------------------------------------- */

static int run(hull* h, const char* out_path) {
    FILE* out;
    float largest = 0;
    size_t i;
    int status, iterations = 0;
    if (h->count < 4) {
        fprintf(stderr, "naive_quickhull: %zu points; a 3-D hull needs at least 4\n", h->count);
        return EXIT_NO_HULL;
    }
    h->p = malloc(h->count * sizeof *h->p);
    h->status = calloc(h->count, sizeof *h->status);
    h->owner = malloc(h->count * sizeof *h->owner);
    if (!h->p || !h->status || !h->owner) {
        fprintf(stderr, "naive_quickhull: out of memory\n");
        return EXIT_FAILED;
    }
    for (i = 0; i < h->count; ++i) {
        h->p[i].x = (float)h->input[3 * i], h->p[i].y = (float)h->input[3 * i + 1], h->p[i].z = (float)h->input[3 * i + 2];
        h->owner[i] = -1;
        largest = fmaxf(largest, fmaxf(fabsf(h->p[i].x), fmaxf(fabsf(h->p[i].y), fabsf(h->p[i].z))));
    }
#ifdef TOL_ABS
    h->tol = TOL_ABS; (void)largest;
#else
    h->tol = TOL_ULPS * FLT_EPSILON * largest;
#endif
    if (!(out = fopen(out_path, "w"))) {
        fprintf(stderr, "naive_quickhull: cannot write %s: %s\n", out_path, strerror(errno));
        return EXIT_FAILED;
    }
    hse_init(&h->w, out);
    hse_header(&h->w, "naive_quickhull (tests/naive_hull)", 3, h->tol, h->input, h->count);
    status = setup(h);
    while (status == 0 && !h->w.error) {
        const int step = iteration(h, iterations + 1);
        if (step == 1) break;
        if (step < 0) status = EXIT_NO_HULL;  /* the stream stays: it shows how the hull broke */
        else ++iterations;
    }
    if (status == 0) finish(h, iterations);
    const int unwritten = hse_close(&h->w);
    if (fclose(out) != 0 || unwritten) {
        fprintf(stderr, "naive_quickhull: writing %s failed: %s\n", out_path,
                h->w.error == HSE_EARG ? "an event the stream cannot hold" : strerror(h->w.saved_errno ? h->w.saved_errno : errno));
        return EXIT_FAILED;
    }
    if (status != 0 && h->face_count == 0) remove(out_path);
    return status;
}

int main(int argc, char** argv) {
    hull h;
    int status;
    if (argc != 3) {
        fprintf(stderr, "usage: naive_quickhull POINTS.txt OUT.jsonl\n");
        return EXIT_USAGE;
    }
    memset(&h, 0, sizeof h);
    status = read_points(argv[1], &h);
    if (status == 0) status = run(&h, argv[2]);
    free(h.input), free(h.p), free(h.status), free(h.owner), free(h.faces);
    return status;
}
