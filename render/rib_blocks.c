/* rib_blocks.c: the RIB requests that bracket others: SolidBegin (the
 * primitives inside render as surfaces; only balance is checked),
 * MotionBegin (only a block's first request is played), ObjectBegin
 * (requests recorded in the scene arena, replayed by ObjectInstance) and
 * ReadArchive and Procedural's DelayedReadArchive and RunProgram (the
 * lexer's input swapped for the archive's or the program's output, then
 * restored). Replays and archives go back through rib.c's dispatch. */
#include <errno.h>
#include <signal.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include "rib_private.h"

/* ---- requests: blocks ------------------------------------------------ */

/* SolidBegin "primitive"|"union"|"intersection"|"difference" and SolidEnd:
 * without solid modelling the primitives inside render as surfaces
 * (RISpec); the blocks are checked for balance. */
void req_solidbegin(Rib *r, const RibArgs *a, int variant)
{
    static const char *const ops[] = {"primitive", "union", "intersection", "difference"};
    int pos = 0;
    const char *op = rib_take_str(r, a, &pos, "the solid operation");
    if (!op || rib_no_more(r, a, pos) < 0)
        return;
    size_t i = 0;
    while (i < 4 && strcmp(op, ops[i]) != 0)
        i++;
    if (i == 4) {
        rib_error(r, r->req_line, "unknown solid operation '%s' (primitive, union, intersection, "
                  "difference)", op);
        return;
    }
    if (i > 0 && !r->solid_warned) {
        rib_warning(r, r->req_line, "solid modelling is not supported: the primitives of "
                    "'SolidBegin \"%s\"' are rendered as surfaces", op);
        r->solid_warned = 1;
    }
    rib_push(r, LV_SOLID);
}

void req_solidend(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) == 0)
        rib_pop(r, LV_SOLID);
}

/* MotionBegin [t0 t1 ...]: without motion blur only the first request of
 * the block (its t0 value) is applied; the others are skipped. */
void req_motionbegin(Rib *r, const RibArgs *a, int variant)
{
    if (r->in_motion) {
        rib_error(r, r->req_line, "'MotionBegin' inside the 'MotionBegin' at line %d",
                  r->motion_line);
        return;
    }
    float t[64];
    int n = a->len == 1 && !a->data[0].is_str ? a->data[0].n : -1;
    if (n < 1 || n > 64) {
        rib_error(r, r->req_line, "'MotionBegin' expects an array of 1 to 64 times");
        return;
    }
    int pos = 0;
    if (rib_take_nums(r, a, &pos, t, n) < 0)
        return;
    for (int i = 1; i < n; i++)
        if (!(t[i] > t[i - 1])) {
            rib_warning(r, r->req_line, "'MotionBegin' times are not increasing");
            break;
        }
    r->in_motion = 1;
    r->motion_line = r->req_line;
    r->motion_times = n;
    r->motion_seen = 0;
}

void req_motionend(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) < 0)
        return;
    if (!r->in_motion) {
        rib_error(r, r->req_line, "'MotionEnd' without a matching 'MotionBegin'");
        return;
    }
    if (r->motion_seen != r->motion_times)
        rib_warning(r, r->req_line, "the 'MotionBegin' at line %d has %d time%s but %d request%s",
                    r->motion_line, r->motion_times, r->motion_times == 1 ? "" : "s",
                    r->motion_seen, r->motion_seen == 1 ? "" : "s");
    r->in_motion = 0;
}

/* ObjectBegin handle ... ObjectEnd: the requests between are kept, not
 * played; ObjectInstance handle plays them where it stands, inside an
 * attribute block, so the object sees the attributes current at the
 * instance and its transforms compose with the instance's. */
void req_objectbegin(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *h = rib_handle(r, a, &pos, "an object handle");
    if (!h || rib_no_more(r, a, pos) < 0)
        return;
    r->defining = 1;
    r->object_line = r->req_line;
    r->object_handle = h;
    r->object_reqs.len = 0;
}

/* The recorded requests of the definition that ends, kept in the scene
 * arena under its handle in `into`. */
static void rib_end_definition(Rib *r, RibObjectBuf *into)
{
    RibObject o = {r->object_handle, NULL, r->object_reqs.len};
    if (o.nreqs) {
        o.reqs = sl_arena_alloc(&r->scene->arena, sizeof *o.reqs * (size_t)o.nreqs);
        memcpy(o.reqs, r->object_reqs.data, sizeof *o.reqs * (size_t)o.nreqs);
    }
    SL_PUSH(*into, o);
    r->defining = 0;
    r->object_reqs.len = 0;
}

void req_objectend(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) < 0)
        return;
    if (r->defining != 1) {
        rib_error(r, r->req_line, "'ObjectEnd' without a matching 'ObjectBegin'");
        return;
    }
    rib_end_definition(r, &r->objects);
}

/* ArchiveBegin "name" ... ArchiveEnd (RISpec 3.3's inline archives): every
 * request between is kept, options and world blocks included, and
 * ReadArchive "name" plays them in place as it would a file of that name. */
void req_archivebegin(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the archive name");
    if (!name)
        return;
    RibParams ps = {0};
    if (rib_take_params(r, a, pos, &ps) == 0)
        for (int i = 0; i < ps.len; i++)
            rib_warning(r, ps.data[i].line, "'ArchiveBegin' parameter '%s' (ignored)",
                        ps.data[i].name);
    SL_BUF_FREE(ps);
    r->defining = 2;
    r->object_line = r->req_line;
    r->object_handle = rib_scene_str(r, name);
    r->object_reqs.len = 0;
}

void req_archiveend(Rib *r, const RibArgs *a, int variant)
{
    if (rib_no_more(r, a, 0) < 0)
        return;
    if (r->defining != 2) {
        rib_error(r, r->req_line, "'ArchiveEnd' without a matching 'ArchiveBegin'");
        return;
    }
    rib_end_definition(r, &r->archives);
}

/* The request being read, kept in the scene arena for an object. */
void rib_record(Rib *r, const RibArgs *a)
{
    RibRecorded q;
    memset(&q, 0, sizeof q);
    memcpy(q.name, r->req_name, strlen(r->req_name) + 1);
    q.file = r->file;
    q.line = r->req_line;
    q.nvals = a->len;
    SlArena *ar = &r->scene->arena;
    if (a->len)
        q.vals = sl_arena_alloc(ar, sizeof *q.vals * (size_t)a->len);
    for (int i = 0; i < a->len; i++) {
        RibVal v = a->data[i];
        if (v.is_str) {
            char **ss = sl_arena_alloc(ar, sizeof *ss * (size_t)(v.n ? v.n : 1));
            for (int k = 0; k < v.n; k++)
                ss[k] = sl_arena_strdup(ar, v.s[k], strlen(v.s[k]));
            v.s = ss;
        } else if (v.n) {
            float *f = sl_arena_alloc(ar, sizeof *f * (size_t)v.n);
            memcpy(f, v.f, sizeof *f * (size_t)v.n);
            v.f = f;
        }
        q.vals[i] = v;
    }
    SL_PUSH(r->object_reqs, q);
}

/* Play the recorded requests of an object or an inline archive in place;
 * `what` is the request that plays them. */
static void rib_play_recorded(Rib *r, const RibObject *o, const char *what)
{
    if (r->nest >= RIB_MAX_NESTING) {
        rib_error(r, r->req_line, "'%s' of '%s' nested more than %d deep (does it play "
                  "itself?)", what, o->handle, RIB_MAX_NESTING);
        return;
    }
    const char *file = r->file;
    int line = r->req_line;
    int motion[4] = {r->in_motion, r->motion_line, r->motion_times, r->motion_seen};
    r->in_motion = 0;                /* the playing is one request of a motion block */
    r->nest++;
    for (int i = 0; i < o->nreqs && !r->stop; i++) {
        const RibRecorded *q = &o->reqs[i];
        RibArgs qa = {q->vals, q->nvals, q->nvals};
        r->file = q->file;
        r->req_line = q->line;
        memcpy(r->req_name_buf, q->name, sizeof q->name);
        r->req_name = r->req_name_buf;
        rib_dispatch(r, &qa);
    }
    r->nest--;
    r->file = file;
    r->req_line = line;
    r->req_name = what;
    if (r->in_motion)
        rib_warning(r, r->motion_line, "'MotionBegin' has no 'MotionEnd' in '%s'", o->handle);
    r->in_motion = motion[0], r->motion_line = motion[1];
    r->motion_times = motion[2], r->motion_seen = motion[3];
}

void req_objectinstance(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *h = rib_handle(r, a, &pos, "an object handle");
    if (!h || rib_no_more(r, a, pos) < 0)
        return;
    int oi = r->objects.len - 1;
    while (oi >= 0 && strcmp(r->objects.data[oi].handle, h) != 0)
        oi--;
    if (oi < 0) {
        rib_error(r, r->req_line, "'ObjectInstance': no object has the handle '%s'", h);
        return;
    }
    if (r->nest >= RIB_MAX_NESTING) {
        rib_error(r, r->req_line, "'ObjectInstance' of '%s' nested more than %d deep (does an "
                  "object instance itself?)", h, RIB_MAX_NESTING);
        return;
    }
    rib_push(r, LV_OBJECT);
    rib_play_recorded(r, &r->objects.data[oi], "ObjectInstance");
    rib_pop(r, LV_OBJECT);
}

/* The requests of `text` (named `file` in messages) played in place: the
 * reader's input is saved, swapped and restored. `what` names the request
 * that reads it ("ReadArchive", "Procedural"). */
static void rib_play_text(Rib *r, const char *text, size_t len, const char *file,
                          const char *what)
{
    const char *src = r->src, *ofile = r->file;
    size_t slen = r->len, spos = r->pos;
    int line = r->line, have_look = r->have_look, req_line = r->req_line;
    Token look = r->look;
    r->src = text, r->len = len, r->pos = 0, r->line = 1, r->have_look = 0;
    r->file = rib_scene_str(r, file);
    int motion[4] = {r->in_motion, r->motion_line, r->motion_times, r->motion_seen};
    r->in_motion = 0;                /* the archive is one request of a motion block */
    r->nest++;
    rib_run_requests(r);
    r->nest--;
    if (r->in_motion)
        rib_warning(r, r->line, "'MotionBegin' at line %d has no 'MotionEnd'", r->motion_line);
    r->in_motion = motion[0], r->motion_line = motion[1];
    r->motion_times = motion[2], r->motion_seen = motion[3];
    r->src = src, r->len = slen, r->pos = spos, r->line = line, r->have_look = have_look;
    r->look = look, r->file = ofile, r->req_line = req_line;
    r->req_name = what;
}

/* An archive's requests, read in place. A relative name is looked for from
 * the current folder first (as PRMan does), then from the folder of the
 * file that reads it. */
static void rib_read_archive(Rib *r, const char *name, const char *what)
{
    if (r->nest >= RIB_MAX_NESTING) {
        rib_error(r, r->req_line, "'%s' of '%s' nested more than %d deep (does an archive read "
                  "itself?)", what, name, RIB_MAX_NESTING);
        return;
    }
    char *path = sl_strdup(name);
    const char *slash = strrchr(r->file, '/');
    if (name[0] != '/' && !rib_file_exists(path) && slash) {
        size_t n = (size_t)(slash - r->file) + 1 + strlen(name) + 1;
        char *alt = sl_malloc(n);
        snprintf(alt, n, "%.*s/%s", (int)(slash - r->file), r->file, name);
        if (rib_file_exists(alt)) {
            sl_free(path);
            path = alt;
        } else {
            sl_free(alt);
        }
    }
    char err[512];
    size_t len = 0;
    RibLimits lim = rib_limits(r);
    char *text = rib_read_text(path, &len, &lim, err, sizeof err);
    if (!text)
        rib_error(r, r->req_line, "'%s': cannot read '%s': %s", what, name, err);
    else
        rib_play_text(r, text, len, path, what);
    sl_free(text);
    sl_free(path);
}

/* ReadArchive "file": the requests of another RIB file, read in place. */
void req_readarchive(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *name = rib_take_str(r, a, &pos, "the archive name");
    if (!name || rib_no_more(r, a, pos) < 0)
        return;
    for (int i = r->archives.len - 1; i >= 0; i--)
        if (strcmp(r->archives.data[i].handle, name) == 0) {
            rib_play_recorded(r, &r->archives.data[i], "ReadArchive");
            return;
        }
    rib_read_archive(r, name, "ReadArchive");
}

/* RunProgram: the program (a shell command) gets "detail args\n" on its
 * standard input, as RISpec's protocol says, and its standard output is
 * RIB, up to a 0377 byte or its end; the renderer closes the input after
 * the one request, so the program ends. NULL (after a message) when it
 * cannot be run. */
static char *rib_run_program(Rib *r, const char *prog, const char *args, size_t *lenp)
{
    if (r->scene->opt.sandbox) {
        rib_error(r, r->req_line, "'Procedural' \"RunProgram\" '%s': no programs are run here",
                  prog);
        return NULL;
    }
    int in[2], out[2];
    if (pipe(in) < 0) {
        rib_error(r, r->req_line, "'Procedural' \"RunProgram\" '%s': %s", prog, strerror(errno));
        return NULL;
    }
    if (pipe(out) < 0) {
        rib_error(r, r->req_line, "'Procedural' \"RunProgram\" '%s': %s", prog, strerror(errno));
        close(in[0]), close(in[1]);
        return NULL;
    }
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        rib_error(r, r->req_line, "'Procedural' \"RunProgram\" '%s': %s", prog, strerror(errno));
        close(in[0]), close(in[1]), close(out[0]), close(out[1]);
        return NULL;
    }
    if (pid == 0) {
        dup2(in[0], 0);
        dup2(out[1], 1);
        close(in[0]), close(in[1]), close(out[0]), close(out[1]);
        execl("/bin/sh", "sh", "-c", prog, (char *)NULL);
        _exit(127);
    }
    close(in[0]);
    close(out[1]);
    const Options *o = &r->scene->opt;
    char head[64];
    int hn = snprintf(head, sizeof head, "%g ", (double)o->xres * (double)o->yres);
    void (*old)(int) = signal(SIGPIPE, SIG_IGN);   /* a program that reads nothing */
    if (write(in[1], head, (size_t)hn) == hn && write(in[1], args, strlen(args)) >= 0)
        (void)!write(in[1], "\n", 1);
    close(in[1]);
    signal(SIGPIPE, old);
    size_t cap = 4096, len = 0;
    RibLimits lim = rib_limits(r);
    uint64_t limit = lim.input;
    RibScan scan;
    rib_scan_init(&scan, lim.token, lim.request);
    char *text = sl_malloc(cap), endless[400] = "";
    ssize_t got;
    while ((got = read(out[0], text + len, cap - len)) != 0) {
        if (got < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        int stop = rib_scan(&scan, text + len, (size_t)got, endless, sizeof endless) < 0;
        len += (size_t)got;
        if (len > limit || stop) {
            kill(pid, SIGKILL);
            break;
        }
        if (len == cap)
            text = sl_realloc(text, cap *= 2);
    }
    close(out[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    if (len > limit || endless[0]) {
        char err[512];
        if (endless[0])
            snprintf(err, sizeof err, "%s", endless);
        else
            rib_too_large(err, sizeof err, text, (size_t)limit, limit);
        rib_error(r, r->req_line, "'Procedural' \"RunProgram\" '%s': its output has %s", prog,
                  err);
        sl_free(text);
        return NULL;
    }
    if (len && (unsigned char)text[len - 1] == 0377)
        len--;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        rib_warning(r, r->req_line, "'Procedural' \"RunProgram\" '%s' %s %d (its output, %zu "
                    "bytes, is read)", prog, WIFEXITED(status) ? "exited with status" :
                    "was stopped by signal", WIFEXITED(status) ? WEXITSTATUS(status) :
                    WTERMSIG(status), len);
    *lenp = len;
    return text;
}

/* Procedural "DelayedReadArchive" ["file"] [bound] and "RunProgram"
 * ["program" "args"] [bound]: the archive is read, and the program run,
 * at once, in an attribute block of their own (the bound, xmin xmax ymin
 * ymax zmin zmax in object space, is checked but not used for culling);
 * "DynamicLoad" cannot load PRMan's plug-ins and is skipped with a
 * warning. */
void req_procedural(Rib *r, const RibArgs *a, int variant)
{
    int pos = 0;
    const char *kind = rib_take_str(r, a, &pos, "the procedural's name");
    if (!kind)
        return;
    const RibVal *data = pos < a->len ? &a->data[pos] : NULL;
    if (!data || !data->is_str || data->n < 1) {
        rib_error(r, r->req_line, "'Procedural' \"%s\" expects an array of strings", kind);
        return;
    }
    pos++;
    float bound[6];
    if (rib_take_nums(r, a, &pos, bound, 6) < 0 || rib_no_more(r, a, pos) < 0 ||
        rib_need_world(r) < 0)
        return;
    int dra = strcmp(kind, "DelayedReadArchive") == 0, run = strcmp(kind, "RunProgram") == 0;
    if (!dra && !run) {
        rib_warning(r, r->req_line, "'Procedural' \"%s\" is not supported (only "
                    "\"DelayedReadArchive\" and \"RunProgram\"): skipped", kind);
        return;
    }
    if (!(bound[0] <= bound[1] && bound[2] <= bound[3] && bound[4] <= bound[5]))
        rib_warning(r, r->req_line, "'Procedural' bound %g %g %g %g %g %g is empty (the "
                    "procedural is read anyway)", bound[0], bound[1], bound[2], bound[3],
                    bound[4], bound[5]);
    if (r->nest >= RIB_MAX_NESTING) {
        rib_error(r, r->req_line, "'Procedural' nested more than %d deep", RIB_MAX_NESTING);
        return;
    }
    const char *first = rib_scene_str(r, data->s[0]);
    const char *args = rib_scene_str(r, data->n > 1 ? data->s[1] : "");
    rib_push(r, LV_OBJECT);
    if (dra) {
        rib_read_archive(r, first, "Procedural");
    } else {
        size_t len = 0;
        char *text = rib_run_program(r, first, args, &len);
        if (text) {
            char name[300];
            snprintf(name, sizeof name, "%.280s (output)", first);
            rib_play_text(r, text, len, name, "Procedural");
        }
        sl_free(text);
    }
    rib_pop(r, LV_OBJECT);
}
