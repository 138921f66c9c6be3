/* rib.h: reading a RenderMan Interface Bytestream (text or binary RIB,
 * either gzip-compressed) into a Scene.
 *
 * The reader tokenises the text, groups each request with its arguments
 * (positional values, then "type name" value parameter pairs), and plays the
 * requests against a graphics state (attribute and transform stacks) that
 * emits primitives into the Scene. At every WorldEnd the scene is complete:
 * the reader calls `world_end` so the caller can render it; the next
 * WorldBegin starts a fresh primitive list while options persist.
 *
 * Diagnostics go to `diag` as "file:line: error: message" (or warning); an
 * unknown request is a warning and is skipped, a malformed one an error, and
 * parsing goes on after both. The Scene counts them (nwarnings, nerrors).
 * ReadArchive reads another file in place (its messages name it);
 * ObjectBegin/ObjectEnd keep requests that ObjectInstance plays again. */
#ifndef RENDER_RIB_H
#define RENDER_RIB_H

#include <stddef.h>
#include <stdio.h>
#include "scene.h"

typedef void (*RibWorldFn)(Scene *scene, void *user);
/* A diagnostic handed over instead of printed: where (the file and line
 * it would print), whether it is an error, and the message alone. */
typedef void (*RibReportFn)(void *user, const char *file, int line, int is_error,
                            const char *message);

/* Warnings printed per parse (a file and the archives it reads); the
 * rest are counted in Scene.nwarnings, and one line says they are not
 * shown. */
#define RIB_MAX_WARNINGS_SHOWN 100

typedef struct {
    FILE *diag;              /* where messages go; NULL: stderr */
    const char *searchpath;  /* searched for shaders before the defaults (--searchpath); may be NULL */
    int threads;             /* > 0: overrides Option "render" "threads" (-t) */
    RibWorldFn world_end;    /* called at each WorldEnd with the complete scene; may be NULL */
    void *user;              /* handed to world_end and report */
    RibReportFn report;      /* NULL: messages are printed on diag */
    int max_errors;          /* stop after this many errors; 0: 20 */
    uint64_t max_input;      /* bytes of RIB a file, archive or program's output may
                                have (--max-input); 0: RIB_DEFAULT_MAX_INPUT */
    uint64_t max_token;      /* bytes of one token (--max-token); 0: RIB_DEFAULT_MAX_TOKEN */
    uint64_t max_request;    /* bytes of one request with its values (--max-request);
                                0: RIB_DEFAULT_MAX_REQUEST */
} RibConfig;

/* Larger than any sane RIB (which comes split into archives long before),
 * small enough that an endless stream (/dev/zero, a program that never
 * stops) is refused in seconds. */
#define RIB_DEFAULT_MAX_INPUT ((uint64_t)1 << 30)
/* A token (a word, a number, a quoted string, a comment) longer than any
 * RIB writes, and a request (its name and all its values, binary arrays
 * included) larger than a mesh of a few million points in text: input that
 * never ends one is refused after this much, not at the input limit. */
#define RIB_DEFAULT_MAX_TOKEN ((uint64_t)1 << 20)
#define RIB_DEFAULT_MAX_REQUEST ((uint64_t)1 << 26)

/* Parse the RIB file at `path` ("-": the standard input) into `scene`
 * (scene_init'ed by the caller). cfg may be NULL. Returns 0, or -1 when there were errors (including a file
 * that cannot be read). */
int rib_parse_file(Scene *scene, const char *path, const RibConfig *cfg);

/* The same over text in memory; `name` stands for the file in messages and
 * shaders are searched relative to the current directory. */
int rib_parse_mem(Scene *scene, const char *text, size_t len, const char *name,
                  const RibConfig *cfg);

#endif
