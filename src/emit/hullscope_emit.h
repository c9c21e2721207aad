/* hullscope_emit.h: write a hullscope event stream from your own hull code.
 *
 * MIT License. Copyright (c) the hullscope authors.
 *
 * Permission is hereby granted, free of charge, to any person obtaining a copy of this software
 * and associated documentation files (the "Software"), to deal in the Software without
 * restriction, including without limitation the rights to use, copy, modify, merge, publish,
 * distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the
 * Software is furnished to do so, subject to the following conditions:
 *
 * The above copyright notice and this permission notice shall be included in all copies or
 * substantial portions of the Software.
 *
 * THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING
 * BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND
 * NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM,
 * DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
 * OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
 *
 * ---------------------------------------------------------------------------------------------
 * One header, C99 or C++, no dependencies beyond the C library. It writes the JSON-lines stream
 * that `hullscope check`, `view`, `render` and `trace` read (README "Event stream"; the schema
 * is src/io/event_stream.schema.json). Every function is static inline: include it anywhere.
 *
 * Instrumenting a QuickHull, call by call:
 *
 *   hse_writer w;
 *   hse_init(&w, file);                          an open FILE*, "w" mode
 *   hse_header(&w, "myhull 1.0", 3, tol, xyz, n) the input points (3 doubles each) and the
 *                                                tolerance the hull uses (or hse_header_begin,
 *                                                hse_header_point for each, hse_header_end)
 *   hse_stage(&w, HSE_STAGE_SETUP, 0, "setup")
 *   hse_simplex_search(...)                      optional: the points that fixed the simplex
 *   hse_dimension(&w, 3, 3, HSE_FALLBACK_NONE, tol, -1, NULL)   before any face is made
 *   hse_faces_created(...)                       the simplex, with the planes you test against
 *   hse_points_moved(... HSE_POINT_VERTEX ...)   its corners; then the points you assign to a
 *                                                face (ASSIGNED, with the faces) and the ones
 *                                                you drop (INTERIOR)
 *   for each iteration i = 1, 2, ...:
 *     hse_stage(&w, HSE_STAGE_ITERATION, i, label)
 *     hse_extreme_point(face, point, distance)   the point you add and the face it came from
 *     hse_visible_faces(...)                     the faces you found seeing it
 *     hse_horizon(...)                           the horizon loop you built the cone on
 *     hse_faces_deleted(...)                     the visible faces, gone
 *     hse_faces_created(...)                     the cone's faces
 *     hse_merge / hse_faces_changed / ...        only if your hull merges faces
 *     hse_points_moved(...)                      the new vertex, then the orphaned points
 *                                                (ASSIGNED to new faces, or INTERIOR), and any
 *                                                vertex that left the hull (INTERIOR)
 *   hse_stage(&w, HSE_STAGE_FINISH, n, "finish")
 *   hse_done(...)                                the counts of the finished hull
 *   if (hse_close(&w) != 0) ...                  flushes; nonzero if any write failed
 *
 * Write what the hull really did, with the planes it really used: `hullscope check` judges the
 * hull at the end of every stage, so the first stage it rejects is where your code went wrong.
 * Ids: points are input indices; faces are numbered 0, 1, 2, ... in the order they are made and
 * never reused. Polygons are counter-clockwise seen from outside. A plane is a unit normal and
 * an offset: distance(p) = dot(normal, p) - offset. In a 2-D run (hse_dimension with dimension
 * 2) faces are edges and the writer names the events so ("edges_created", ...).
 *
 * Numbers: doubles are written exactly, as C99 hexadecimal strings ("0x1.8p+1") made here
 * without printf, so a locale's decimal comma cannot break them; set w.decimal = 1 after
 * hse_init for readable %.17g numbers instead (also exact). NaN is written as null, infinities
 * as "inf" and "-inf"; the reader rejects non-finite planes, points and tolerances.
 *
 * Errors: every function returns 0, or the first error kept in w.error (HSE_EWRITE: the stream
 * could not be written, errno in w.saved_errno; HSE_EARG: an argument no stream may hold, such
 * as a polygon of fewer than 2 vertices or an enumeration out of range). After an error
 * nothing more is written.
 */
#ifndef HULLSCOPE_EMIT_H
#define HULLSCOPE_EMIT_H

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HSE_STREAM_FORMAT 3
#define HSE_EWRITE 1
#define HSE_EARG 2

/* The enumerations, in the order and with the names of hullscope's events.hpp. */
typedef enum { HSE_STAGE_SETUP, HSE_STAGE_ITERATION, HSE_STAGE_FINISH, HSE_STAGE_STEP } hse_stage_kind;
typedef enum { HSE_FALLBACK_NONE, HSE_FALLBACK_POLYGON, HSE_FALLBACK_SEGMENT, HSE_FALLBACK_POINT } hse_fallback;
typedef enum {
    HSE_POINT_UNPROCESSED, HSE_POINT_ASSIGNED, HSE_POINT_COPLANAR,
    HSE_POINT_INTERIOR, HSE_POINT_VERTEX, HSE_POINT_REMOVED, HSE_POINT_OUTSIDE
} hse_point_status;
typedef enum { HSE_MERGE_COPLANAR, HSE_MERGE_CONCAVE, HSE_MERGE_INVERTED } hse_merge_reason;
typedef enum { HSE_RULE_CENTROID, HSE_RULE_CORNER, HSE_RULE_REPAIR } hse_merge_rule;

static const char* const hse_stage_kind_names[] = {"setup", "iteration", "finish", "step"};
static const char* const hse_fallback_names[] = {"none", "polygon", "segment", "point"};
static const char* const hse_point_status_names[] = {"unprocessed", "assigned", "coplanar",
                                                     "interior",    "vertex",   "removed",
                                                     "outside"};
static const char* const hse_merge_reason_names[] = {"coplanar", "concave", "inverted"};
static const char* const hse_merge_rule_names[] = {"centroid", "corner", "repair"};

/* One horizon edge: tail -> head as in the visible face `inside`; `outside` the face across it
 * that stays; outside_distance the extreme point's distance above `outside` (NAN if unknown). */
typedef struct {
    int tail, head, inside, outside;
    double outside_distance;
} hse_horizon_edge;

typedef struct {
    FILE* out;
    int error;        /* 0, HSE_EWRITE or HSE_EARG: the first error */
    int saved_errno;  /* errno when the write failed */
    int decimal;      /* 1: doubles as %.17g; 0 (default): hexadecimal strings */
    int dimension;    /* from hse_dimension: 2 names faces edges */
    int in_header;    /* between hse_header_begin and hse_header_end: points written so far + 1 */
} hse_writer;

static inline void hse_init(hse_writer* w, FILE* out) {
    memset(w, 0, sizeof *w);
    w->out = out;
    w->dimension = 3;
}

/* ---- the writer's primitives (internal) ---------------------------------------------------- */

static inline int hse__fail(hse_writer* w, int error) {
    if (!w->error) {
        w->error = error;
        w->saved_errno = errno;
    }
    return w->error;
}

static inline int hse__puts(hse_writer* w, const char* s) {
    if (w->error) return w->error;
    if (fputs(s, w->out) == EOF) return hse__fail(w, HSE_EWRITE);
    return 0;
}

static inline int hse__int(hse_writer* w, long long v) {
    if (w->error) return w->error;
    if (fprintf(w->out, "%lld", v) < 0) return hse__fail(w, HSE_EWRITE);
    return 0;
}

/* A finite double as "0x1.<hex>p<exp>" from its bits, the form strtod reads back exactly. */
static inline void hse__hex_double(double v, char* buf) {
    static const char digits[] = "0123456789abcdef";
    uint64_t bits, mantissa;
    int exponent, i, n = 0, last;
    char* p = buf;
    memcpy(&bits, &v, sizeof bits);
    mantissa = bits & ((UINT64_C(1) << 52) - 1);
    exponent = (int)((bits >> 52) & 0x7ff);
    if (bits >> 63) *p++ = '-';
    *p++ = '0';
    *p++ = 'x';
    if (exponent == 0 && mantissa == 0) {
        strcpy(p, "0p+0");
        return;
    }
    *p++ = exponent == 0 ? '0' : '1';  /* subnormals: 0x0.<mantissa>p-1022 */
    exponent = exponent == 0 ? -1022 : exponent - 1023;
    last = 0;
    for (i = 0; i < 13; ++i)
        if ((mantissa >> (48 - 4 * i)) & 0xf) last = i + 1;
    if (last > 0) {
        *p++ = '.';
        for (i = 0; i < last; ++i) *p++ = digits[(mantissa >> (48 - 4 * i)) & 0xf];
    }
    *p++ = 'p';
    *p++ = exponent < 0 ? '-' : '+';
    if (exponent < 0) exponent = -exponent;
    {
        char rev[8];
        do rev[n++] = (char)('0' + exponent % 10); while ((exponent /= 10) > 0);
        while (n > 0) *p++ = rev[--n];
    }
    *p = '\0';
}

/* %.17g with whatever the locale uses for a decimal point put back to '.'. */
static inline void hse__decimal_double(double v, char* buf) {
    char raw[64];
    char* p = buf;
    const char* q;
    int in_point = 0;
    snprintf(raw, sizeof raw, "%.17g", v);
    for (q = raw; *q; ++q) {
        const int plain = (*q >= '0' && *q <= '9') || *q == '-' || *q == '+' || *q == 'e';
        if (plain) *p++ = *q;
        else if (!in_point) *p++ = '.';
        in_point = !plain;
    }
    *p = '\0';
}

static inline int hse__double(hse_writer* w, double v) {
    char buf[72];
    if (isnan(v)) return hse__puts(w, "null");
    if (isinf(v)) return hse__puts(w, v > 0 ? "\"inf\"" : "\"-inf\"");
    if (w->decimal) {
        /* "-0" would be read as the integer 0, losing the sign. */
        if (v == 0 && signbit(v)) return hse__puts(w, "-0.0");
        hse__decimal_double(v, buf);
        return hse__puts(w, buf);
    }
    buf[0] = '"';
    hse__hex_double(v, buf + 1);
    strcat(buf, "\"");
    return hse__puts(w, buf);
}

/* A JSON string: quotes, backslashes and control characters escaped; other bytes as given. */
static inline int hse__string(hse_writer* w, const char* s) {
    char esc[8];
    if (hse__puts(w, "\"")) return w->error;
    for (; s && *s; ++s) {
        const unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') {
            esc[0] = '\\', esc[1] = (char)c, esc[2] = '\0';
        } else if (c < 0x20) {
            snprintf(esc, sizeof esc, "\\u%04x", c);
        } else {
            esc[0] = (char)c, esc[1] = '\0';
        }
        if (hse__puts(w, esc)) return w->error;
    }
    return hse__puts(w, "\"");
}

/* ,"name": before a field (every field follows "type"). */
static inline int hse__key(hse_writer* w, const char* name) {
    hse__puts(w, ",\"");
    hse__puts(w, name);
    return hse__puts(w, "\":");
}

static inline int hse__ints(hse_writer* w, const char* name, size_t count, const int* v) {
    size_t i;
    hse__key(w, name);
    hse__puts(w, "[");
    for (i = 0; i < count; ++i) {
        if (i) hse__puts(w, ",");
        hse__int(w, v[i]);
    }
    return hse__puts(w, "]");
}

static inline int hse__doubles(hse_writer* w, const char* name, size_t count, const double* v) {
    size_t i;
    hse__key(w, name);
    hse__puts(w, "[");
    for (i = 0; i < count; ++i) {
        if (i) hse__puts(w, ",");
        hse__double(w, v[i]);
    }
    return hse__puts(w, "]");
}

/* `count` groups of `width` doubles, each an array: points [x,y,z], planes [nx,ny,nz,offset]. */
static inline int hse__tuples(hse_writer* w, const char* name, size_t count, size_t width, const double* v) {
    size_t i, j;
    hse__key(w, name);
    hse__puts(w, "[");
    for (i = 0; i < count; ++i) {
        hse__puts(w, i ? ",[" : "[");
        for (j = 0; j < width; ++j) {
            if (j) hse__puts(w, ",");
            hse__double(w, v[i * width + j]);
        }
        hse__puts(w, "]");
    }
    return hse__puts(w, "]");
}

static inline int hse__int_field(hse_writer* w, const char* name, long long v) {
    hse__key(w, name);
    return hse__int(w, v);
}

static inline int hse__double_field(hse_writer* w, const char* name, double v) {
    hse__key(w, name);
    return hse__double(w, v);
}

static inline int hse__name_field(hse_writer* w, const char* name, const char* const* names, int count, int v) {
    if (v < 0 || v >= count) return hse__fail(w, HSE_EARG);
    hse__key(w, name);
    return hse__string(w, names[v]);
}

/* {"type":"name" (the 2-D name in a 2-D run); an event's fields follow. */
static inline int hse__begin(hse_writer* w, const char* name, const char* name_2d) {
    if (w->in_header) return hse__fail(w, HSE_EARG);
    hse__puts(w, "{\"type\":");
    return hse__string(w, w->dimension == 2 ? name_2d : name);
}

static inline int hse__end(hse_writer* w) { return hse__puts(w, "}\n"); }

/* ---- the header ---------------------------------------------------------------------------- */

/* Begins the first line; then hse_header_point for every input point, then hse_header_end. */
static inline int hse_header_begin(hse_writer* w, const char* writer_name, int input_dimension, double tolerance) {
    if (input_dimension != 2 && input_dimension != 3) return hse__fail(w, HSE_EARG);
    if (!isfinite(tolerance) || tolerance < 0) return hse__fail(w, HSE_EARG);
    hse__puts(w, "{\"hullscope_stream\":");
    hse__int(w, HSE_STREAM_FORMAT);
    hse__int_field(w, "input_dimension", input_dimension);
    hse__double_field(w, "tolerance", tolerance);
    hse__key(w, "writer");
    hse__string(w, writer_name ? writer_name : "");
    hse__key(w, "points");
    hse__puts(w, "[");
    w->in_header = 1;
    return w->error;
}

static inline int hse_header_point(hse_writer* w, double x, double y, double z) {
    if (!w->in_header) return hse__fail(w, HSE_EARG);
    if (!isfinite(x) || !isfinite(y) || !isfinite(z)) return hse__fail(w, HSE_EARG);
    hse__puts(w, w->in_header > 1 ? ",[" : "[");
    hse__double(w, x);
    hse__puts(w, ",");
    hse__double(w, y);
    hse__puts(w, ",");
    hse__double(w, z);
    ++w->in_header;
    return hse__puts(w, "]");
}

static inline int hse_header_end(hse_writer* w) {
    if (!w->in_header) return hse__fail(w, HSE_EARG);
    w->in_header = 0;
    return hse__puts(w, "]}\n");
}

/* The whole header from `count` points, x y z each, one after another. */
static inline int hse_header(hse_writer* w, const char* writer_name, int input_dimension, double tolerance,
                             const double* xyz, size_t count) {
    size_t i;
    hse_header_begin(w, writer_name, input_dimension, tolerance);
    for (i = 0; i < count && !w->error; ++i) hse_header_point(w, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    return hse_header_end(w);
}

/* The header naming a point file (read by hullscope relative to the stream's folder). */
static inline int hse_header_points_file(hse_writer* w, const char* writer_name, int input_dimension,
                                         double tolerance, const char* points_file) {
    if (input_dimension != 2 && input_dimension != 3) return hse__fail(w, HSE_EARG);
    if (!isfinite(tolerance) || tolerance < 0 || !points_file) return hse__fail(w, HSE_EARG);
    hse__puts(w, "{\"hullscope_stream\":");
    hse__int(w, HSE_STREAM_FORMAT);
    hse__int_field(w, "input_dimension", input_dimension);
    hse__double_field(w, "tolerance", tolerance);
    hse__key(w, "writer");
    hse__string(w, writer_name ? writer_name : "");
    hse__key(w, "points_file");
    hse__string(w, points_file);
    return hse__puts(w, "}\n");
}

/* ---- structure ----------------------------------------------------------------------------- */

/* Where a step begins: every event up to the next stage belongs to it. label may be NULL. */
static inline int hse_stage(hse_writer* w, hse_stage_kind kind, int number, const char* label) {
    hse__begin(w, "stage", "stage");
    hse__name_field(w, "kind", hse_stage_kind_names, 4, (int)kind);
    hse__int_field(w, "number", number);
    hse__key(w, "label");
    hse__string(w, label ? label : "");
    return hse__end(w);
}

/* The run's affine dimension (0..3), before any face is made. normal: the plane's unit normal
 * in a 2-D run (dropped_axis 0, 1 or 2), else NULL (zero) with dropped_axis -1. */
static inline int hse_dimension(hse_writer* w, int dimension, int input_dimension, hse_fallback fallback,
                                double tolerance, int dropped_axis, const double* normal) {
    static const double zero[3] = {0, 0, 0};
    hse__begin(w, "dimension", "dimension");
    hse__int_field(w, "dimension", dimension);
    hse__int_field(w, "input_dimension", input_dimension);
    hse__name_field(w, "fallback", hse_fallback_names, 4, (int)fallback);
    hse__double_field(w, "tolerance", tolerance);
    hse__int_field(w, "dropped_axis", dropped_axis);
    hse__doubles(w, "normal", 3, normal ? normal : zero);
    hse__end(w);
    w->dimension = dimension;
    return w->error;
}

static inline int hse_done(hse_writer* w, int iterations, int vertices, int faces, int edges, int merges,
                           int inverted_repairs, double tolerance) {
    hse__begin(w, "done", "done");
    hse__int_field(w, "iterations", iterations);
    hse__int_field(w, "vertices", vertices);
    hse__int_field(w, "faces", faces);
    hse__int_field(w, "edges", edges);
    hse__int_field(w, "merges", merges);
    hse__int_field(w, "inverted_repairs", inverted_repairs);
    hse__double_field(w, "tolerance", tolerance);
    return hse__end(w);
}

/* ---- mutations ----------------------------------------------------------------------------- */

/* Faces: face i is vertices[sizes[0] + ... + sizes[i-1] ...] (sizes[i] of them, at least 3, 2
 * in a 2-D run), its plane planes[4i .. 4i+3] = nx, ny, nz, offset. */
static inline int hse__polygons(hse_writer* w, const char* name, const char* name_2d, size_t count,
                                const int* faces, const int* sizes, const int* vertices, const double* planes) {
    size_t i, total = 0;
    for (i = 0; i < count; ++i) {
        if (sizes[i] < 2) return hse__fail(w, HSE_EARG);
        total += (size_t)sizes[i];
    }
    hse__begin(w, name, name_2d);
    hse__ints(w, "faces", count, faces);
    hse__ints(w, "sizes", count, sizes);
    hse__ints(w, "vertices", total, vertices);
    hse__tuples(w, "planes", count, 4, planes);
    return hse__end(w);
}

static inline int hse_faces_created(hse_writer* w, size_t count, const int* faces, const int* sizes,
                                    const int* vertices, const double* planes) {
    return hse__polygons(w, "faces_created", "edges_created", count, faces, sizes, vertices, planes);
}

/* Live faces given a new polygon and plane (a merge's survivor, a neighbour that lost a vertex). */
static inline int hse_faces_changed(hse_writer* w, size_t count, const int* faces, const int* sizes,
                                    const int* vertices, const double* planes) {
    return hse__polygons(w, "faces_changed", "edges_changed", count, faces, sizes, vertices, planes);
}

/* Faces gone. into: -1, or the face of a merge that absorbed them, which then holds every point
 * that was coplanar with them (one hand-over a face, not one a point). */
static inline int hse_faces_deleted(hse_writer* w, size_t count, const int* faces, int into) {
    hse__begin(w, "faces_deleted", "edges_deleted");
    hse__ints(w, "faces", count, faces);
    if (into >= 0) hse__int_field(w, "into", into);
    return hse__end(w);
}

/* Points given a status: ASSIGNED (outside faces[i]) and COPLANAR (on faces[i]) name a face for
 * each point; the other statuses name none (faces NULL). */
static inline int hse_points_moved(hse_writer* w, hse_point_status status, size_t count, const int* points,
                                   const int* faces) {
    const int with_face = status == HSE_POINT_ASSIGNED || status == HSE_POINT_COPLANAR;
    if (with_face && count > 0 && !faces) return hse__fail(w, HSE_EARG);
    hse__begin(w, "points_moved", "points_moved");
    hse__name_field(w, "status", hse_point_status_names, 6, (int)status);
    hse__ints(w, "points", count, points);
    hse__ints(w, "faces", with_face ? count : 0, faces);
    return hse__end(w);
}

/* Points added to the input: ids the next free indices; positions x y z each. */
static inline int hse_points_added(hse_writer* w, size_t count, const int* points, const double* positions) {
    hse__begin(w, "points_added", "points_added");
    hse__ints(w, "points", count, points);
    hse__tuples(w, "positions", count, 3, positions);
    return hse__end(w);
}

static inline int hse_points_removed(hse_writer* w, size_t count, const int* points) {
    hse__begin(w, "points_removed", "points_removed");
    hse__ints(w, "points", count, points);
    return hse__end(w);
}

/* ---- decisions ----------------------------------------------------------------------------- */

/* The points that fixed the simplex (pair, off-line, off-plane; -1 where the search stopped) and
 * the extents that decided the dimension. */
static inline int hse_simplex_search(hse_writer* w, size_t count, const int* points, double pair_distance,
                                     double line_distance, double plane_distance, double tolerance) {
    hse__begin(w, "simplex_search", "simplex_search");
    hse__ints(w, "points", count, points);
    hse__double_field(w, "pair_distance", pair_distance);
    hse__double_field(w, "line_distance", line_distance);
    hse__double_field(w, "plane_distance", plane_distance);
    hse__double_field(w, "tolerance", tolerance);
    return hse__end(w);
}

/* The face picked and its farthest point, `distance` above its plane. */
static inline int hse_extreme_point(hse_writer* w, int face, int point, double distance) {
    hse__begin(w, "extreme_point", "extreme_point");
    hse__int_field(w, "face", face);
    hse__int_field(w, "point", point);
    hse__double_field(w, "distance", distance);
    return hse__end(w);
}

/* The faces that see the extreme point, with its distance above each. */
static inline int hse_visible_faces(hse_writer* w, size_t count, const int* faces, const double* distances) {
    hse__begin(w, "visible_faces", "visible_edges");
    hse__ints(w, "faces", count, faces);
    hse__doubles(w, "distances", count, distances);
    return hse__end(w);
}

/* The horizon, one closed loop counter-clockwise seen from the extreme point. */
static inline int hse_horizon(hse_writer* w, size_t count, const hse_horizon_edge* edges) {
    size_t i;
    hse__begin(w, "horizon", "horizon");
    hse__key(w, "edges");
    hse__puts(w, "[");
    for (i = 0; i < count; ++i) {
        hse__puts(w, i ? ",{\"tail\":" : "{\"tail\":");
        hse__int(w, edges[i].tail);
        hse__int_field(w, "head", edges[i].head);
        hse__int_field(w, "inside", edges[i].inside);
        hse__int_field(w, "outside", edges[i].outside);
        hse__double_field(w, "outside_distance", edges[i].outside_distance);
        hse__puts(w, "}");
    }
    hse__puts(w, "]");
    return hse__end(w);
}

/* `face` absorbs `absorbed` (and also_absorbed): the test, what it measured and its limit. */
static inline int hse_merge(hse_writer* w, int face, int absorbed, size_t also_count, const int* also_absorbed,
                            hse_merge_reason reason, hse_merge_rule rule, double distance, double limit) {
    hse__begin(w, "merge", "merge");
    hse__int_field(w, "face", face);
    hse__int_field(w, "absorbed", absorbed);
    hse__ints(w, "also_absorbed", also_count, also_absorbed);
    hse__name_field(w, "reason", hse_merge_reason_names, 3, (int)reason);
    hse__name_field(w, "rule", hse_merge_rule_names, 3, (int)rule);
    hse__double_field(w, "distance", distance);
    hse__double_field(w, "limit", limit);
    return hse__end(w);
}

/* A new face found inverted or degenerate; reference is the interior point tested (3 doubles). */
static inline int hse_inverted_face(hse_writer* w, int face, const double* reference, double reference_distance,
                                    double area, int neighbor) {
    hse__begin(w, "inverted_face", "inverted_edge");
    hse__int_field(w, "face", face);
    hse__doubles(w, "reference", 3, reference);
    hse__double_field(w, "reference_distance", reference_distance);
    hse__double_field(w, "area", area);
    hse__int_field(w, "neighbor", neighbor);
    return hse__end(w);
}

/* Flushes the stream (the FILE stays open): 0, or the first error of the whole run. */
static inline int hse_close(hse_writer* w) {
    if (w->error) return w->error;
    if (w->in_header) return hse__fail(w, HSE_EARG);
    if (fflush(w->out) != 0 || ferror(w->out)) return hse__fail(w, HSE_EWRITE);
    return 0;
}

#ifdef __cplusplus
}
#endif

#endif /* HULLSCOPE_EMIT_H */
