/* sltest.c: golden-image tests of one's own shaders.
 *
 *   sltest [--out DIR] [--junit FILE] [--update NAME]... [-v] DIR|FILE.sl...
 *
 * Each .sl file of the folders named (or each file named) is a test whose
 * expectations are comments inside it, the directives of the project's own
 * shader tests (tools/sltest/expect.h; `sltest --help` lists them): what
 * the shader prints on the test grid, the errors and warnings compiling or
 * running it reports, and golden images. A test named NAME (its file name
 * without .sl) works in OUT/NAME (OUT is --out, default ./sltest-out),
 * where its shaders are compiled to .slo. With "// scene: FILE.rib" the
 * scene is rendered there by rendrib (the test's folder and OUT/NAME on
 * the shader search path; on one thread when printed lines are expected,
 * so they come in bucket order), and its printed lines and the warnings
 * naming the test's shader are checked; without one, the grid is shaded
 * as the project's shader tests shade it, and a golden is Ci of an
 * NU x NV grid of slshade ("// image: NU NV").
 *
 * "// golden: IMAGE METRIC" compares OUT/NAME/IMAGE with golden/IMAGE in
 * the test's folder through OpenImageIO (ImageBufAlgo::compare, as idiff
 * counts): it fails when more than failpercent % of the pixels differ by
 * more than fail in some channel, when a channel differs by more than max,
 * or when the RMS difference exceeds rms; a failing image leaves
 * OUT/NAME/IMAGE.diff.exr, |test - golden| per channel. --update NAME
 * runs only the test NAME (repeatable) and, when its other expectations
 * hold, copies its images over its goldens and prints how far each moved.
 *
 * One line per test ("PASS NAME" or "FAIL NAME: the first difference"; -v
 * adds the whole reason), then "N passed, M failed". --junit FILE writes
 * the results as JUnit XML. Exit status: 0 when all passed, 1 when some
 * failed, 2 on a usage error. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "../render/bridge.h"
#include "../render/oiio_bridge.h"
#include "sltest/expect.h"

typedef SL_BUF(char *) Paths;

typedef struct {
    char *path;            /* as given */
    char name[256];
    char dir[PATH_MAX];    /* the test's folder, as given */
    int ok, updating;
    double seconds;
    char why[8192];
    char out[PATH_MAX];    /* OUT/NAME, absolute */
} Test;

typedef struct {
    char bindir[PATH_MAX];
    char out[PATH_MAX];
    const char *junit;
    int verbose;
    SL_BUF(const char *) update;
    void *bridge;
    OiioCompareImagesFn compare;
    OiioWriteDifferenceFn difference;
} Sltest;

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void usage(FILE *f)
{
    fprintf(f, "usage: sltest [--out DIR] [--junit FILE] [--update NAME]... [-v] DIR|FILE.sl...\n"
               "  --out DIR       where each test NAME works, in DIR/NAME (default sltest-out)\n"
               "  --junit FILE    also write the results as JUnit XML\n"
               "  --update NAME   run the test NAME only and re-bless its golden images\n"
               "  -v              print the whole reason of each failure\n"
               "Directives, each in a comment \"// \" of the test's .sl file:\n");
    for (int i = 0; i < ST_NDIRECTIVES; i++)
        fprintf(f, "  // %s %s\n      %s\n", st_directives[i].spelling, st_directives[i].arg,
                st_directives[i].meaning);
}

static int mkdirs(const char *path)
{
    char p[PATH_MAX];
    snprintf(p, sizeof p, "%s", path);
    for (char *s = p + 1; *s; s++)
        if (*s == '/') {
            *s = 0;
            if (mkdir(p, 0777) != 0 && errno != EEXIST)
                return -1;
            *s = '/';
        }
    return mkdir(p, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

/* Empties OUT/NAME of what an earlier run left (files only). */
static void clean_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *de;
    char p[PATH_MAX];
    while ((de = readdir(d)) != NULL) {
        struct stat st;
        snprintf(p, sizeof p, "%s/%s", dir, de->d_name);
        if (lstat(p, &st) == 0 && !S_ISDIR(st.st_mode))
            unlink(p);
    }
    closedir(d);
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return sl_strdup("");
    SL_BUF(char) b = {0};
    int c;
    while ((c = fgetc(f)) != EOF)
        SL_PUSH(b, (char)c);
    SL_PUSH(b, 0);
    fclose(f);
    return b.data;
}

/* Runs argv in cwd with stdout and stderr to files: the exit status, or
 * -1 when it could not run. */
static int run(char *const argv[], const char *cwd, const char *out, const char *err)
{
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        int fo = open(out, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        int fe = open(err, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fo < 0 || fe < 0 || chdir(cwd) != 0)
            _exit(127);
        dup2(fo, 1);
        dup2(fe, 2);
        execv(argv[0], argv);
        dprintf(2, "cannot run %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    int status;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/* The last non-empty line of a tool's stderr, for a one-line reason. */
static void last_line(const char *text, char *line, size_t n)
{
    const char *end = text + strlen(text);
    while (end > text && end[-1] == '\n')
        end--;
    const char *start = end;
    while (start > text && start[-1] != '\n')
        start--;
    snprintf(line, n, "%.*s", (int)(end - start), start);
}

/* The runtime diagnostics of the test's shader in a render's stderr: the
 * lines that name its file, and rendrib's own shader warnings. */
static char *shader_diagnostics(const char *err, const char *slpath, int *count)
{
    SL_BUF(char) b = {0};
    size_t pl = strlen(slpath);
    *count = 0;
    for (const char *p = err; *p;) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) + 1 : strlen(p);
        if ((len > pl && strncmp(p, slpath, pl) == 0 && p[pl] == ':') ||
            strncmp(p, "rendrib: warning: ", 18) == 0 || strncmp(p, "rendrib: error: ", 16) == 0) {
            for (size_t i = 0; i < len; i++)
                SL_PUSH(b, p[i]);
            (*count)++;
        }
        p += len;
    }
    SL_PUSH(b, 0);
    return b.data;
}

static int fail(Test *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int fail(Test *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(t->why, sizeof t->why, fmt, ap);
    va_end(ap);
    return 0;
}

static int render_scene(const Sltest *S, Test *t, const StExpect *e)
{
    char scene[PATH_MAX], rel[PATH_MAX * 2], dir[PATH_MAX], tool[PATH_MAX + 16];
    snprintf(rel, sizeof rel, "%s/%s", t->dir, e->scene);
    if (e->scene[0] == '/')
        snprintf(rel, sizeof rel, "%s", e->scene);
    if (!realpath(rel, scene))
        return fail(t, "scene %s: %s", rel, strerror(errno));
    if (!realpath(t->dir, dir))
        return fail(t, "%s: %s", t->dir, strerror(errno));
    char path[PATH_MAX * 2 + 2], out[PATH_MAX + 16], err[PATH_MAX + 16];
    snprintf(path, sizeof path, "%s:%s", t->out, dir);
    snprintf(tool, sizeof tool, "%s/rendrib", S->bindir);
    snprintf(out, sizeof out, "%s/render.out", t->out);
    snprintf(err, sizeof err, "%s/render.err", t->out);
    char *argv[8];
    int k = 0;
    argv[k++] = tool;
    if (e->expect.len) {
        argv[k++] = "-t";
        argv[k++] = "1";
    }
    argv[k++] = "--searchpath";
    argv[k++] = path;
    argv[k++] = scene;
    argv[k] = NULL;
    int rc = run(argv, t->out, out, err);
    char *stdout_text = read_text(out), *stderr_text = read_text(err);
    int ok = 1;
    if (rc != 0) {
        char line[1024];
        last_line(stderr_text, line, sizeof line);
        ok = fail(t, "rendering %s failed (status %d): %s\n%.4000s", e->scene, rc, line, stderr_text);
    } else {
        int nw = 0;
        char *w = shader_diagnostics(stderr_text, t->path, &nw);
        ok = st_compare_output(e, stdout_text, w, nw, t->why, sizeof t->why);
        sl_free(w);
    }
    sl_free(stdout_text);
    sl_free(stderr_text);
    return ok;
}

/* Ci of the grid (slshade) into OUT/NAME/IMAGE for each golden. */
static int shade_grid(const Sltest *S, Test *t, const StExpect *e, const StCompiled *c)
{
    int main_i = 0;
    while (main_i < c->n && c->light[main_i])
        main_i++;
    if (main_i == c->n)
        return fail(t, "a golden of the grid needs a shader that is not a light (or a scene)");
    SL_BUF(char *) args = {0};
    SL_BUF(char *) owned = {0};
    char tool[PATH_MAX + 16], size[2][16];
    snprintf(tool, sizeof tool, "%s/slshade", S->bindir);
    snprintf(size[0], sizeof size[0], "%d", e->image[0]);
    snprintf(size[1], sizeof size[1], "%d", e->image[1]);
    SL_PUSH(args, tool);
    SL_PUSH(args, "-g");
    SL_PUSH(args, size[0]);
    SL_PUSH(args, size[1]);
    for (int i = 0; i < e->params.len; i++) {
        char name[256], value[256];
        if (sscanf(e->params.data[i], "%255s %255[^\n]", name, value) != 2) {
            SL_BUF_FREE(args);
            return fail(t, "'param: %s' needs a name and a value", e->params.data[i]);
        }
        SL_PUSH(args, "-param");
        SL_PUSH(owned, sl_strdup(name));
        SL_PUSH(args, owned.data[owned.len - 1]);
        SL_PUSH(owned, sl_strdup(value));
        SL_PUSH(args, owned.data[owned.len - 1]);
    }
    for (int i = 0; i < c->n; i++)
        if (c->light[i]) {
            char p[PATH_MAX + 160];
            snprintf(p, sizeof p, "%s.slo", c->name[i]);
            SL_PUSH(args, "-light");
            SL_PUSH(owned, sl_strdup(p));
            SL_PUSH(args, owned.data[owned.len - 1]);
        }
    for (int i = 0; i < e->goldens.len; i++) {
        SL_PUSH(args, "-o");
        SL_PUSH(args, "Ci");
        SL_PUSH(args, e->goldens.data[i].image);
    }
    char slo[300];
    snprintf(slo, sizeof slo, "%s.slo", c->name[main_i]);
    SL_PUSH(args, slo);
    SL_PUSH(args, NULL);
    char out[PATH_MAX + 16], err[PATH_MAX + 16];
    snprintf(out, sizeof out, "%s/shade.out", t->out);
    snprintf(err, sizeof err, "%s/shade.err", t->out);
    int rc = run(args.data, t->out, out, err);
    for (int i = 0; i < owned.len; i++)
        sl_free(owned.data[i]);
    SL_BUF_FREE(owned);
    SL_BUF_FREE(args);
    if (rc == 0)
        return 1;
    char *text = read_text(err), line[1024];
    last_line(text, line, sizeof line);
    fail(t, "shading the %dx%d grid failed (status %d): %s\n%.4000s", e->image[0], e->image[1], rc,
         line, text);
    sl_free(text);
    return 0;
}

static int load_bridge(Sltest *S, Test *t)
{
    if (S->compare)
        return 1;
    char err[512];
    if (!S->bridge)
        S->bridge = bridge_open(SL_BRIDGE_PATH, err, sizeof err);
    if (!S->bridge)
        return fail(t, "%s", err);
    if (!BRIDGE_SYM(S->bridge, OIIO_BRIDGE_COMPARE_IMAGES, S->compare) ||
        !BRIDGE_SYM(S->bridge, OIIO_BRIDGE_WRITE_DIFFERENCE, S->difference)) {
        S->compare = NULL;
        return fail(t, "the OpenImageIO bridge %s has no image comparison", SL_BRIDGE_PATH);
    }
    return 1;
}

static void describe(char *s, size_t n, const OiioCompare *r, const StGolden *g)
{
    snprintf(s, n, "rms %.6g, max %.6g at pixel %d,%d, %lld of %lld pixels over %g (%.3g%%)",
             r->rms, r->maxerror, r->maxx, r->maxy, r->nfail, r->npixels, g->fail,
             r->npixels ? 100.0 * (double)r->nfail / (double)r->npixels : 0.0);
}

static int copy_file(const char *from, const char *to)
{
    FILE *a = fopen(from, "rb"), *b = a ? fopen(to, "wb") : NULL;
    int ok = a && b;
    char buf[65536];
    size_t k;
    while (ok && (k = fread(buf, 1, sizeof buf, a)) > 0)
        ok = fwrite(buf, 1, k, b) == k;
    if (a)
        fclose(a);
    if (b && fclose(b) != 0)
        ok = 0;
    return ok ? 0 : -1;
}

/* One golden: compare (or, updating, bless) OUT/NAME/IMAGE. */
static int golden(Sltest *S, Test *t, const StGolden *g)
{
    char img[PATH_MAX * 2], ref[PATH_MAX * 2], err[1024], what[1200];
    snprintf(img, sizeof img, "%s/%s", t->out, g->image);
    snprintf(ref, sizeof ref, "%s/golden/%s", t->dir, g->image);
    if (access(img, R_OK) != 0)
        return fail(t, "%s was not written (is it the name the scene's Display gives?)", g->image);
    if (!load_bridge(S, t))
        return 0;
    OiioCompare r;
    int have_ref = access(ref, R_OK) == 0;
    if (t->updating) {
        char gdir[PATH_MAX + 16];
        snprintf(gdir, sizeof gdir, "%s/golden", t->dir);
        if (have_ref && S->compare(img, ref, g->fail, &r, err, sizeof err) == 0)
            describe(what, sizeof what, &r, g);
        else
            snprintf(what, sizeof what, "%s", have_ref ? err : "new");
        if (mkdirs(gdir) != 0 || copy_file(img, ref) != 0)
            return fail(t, "cannot write %s: %s", ref, strerror(errno));
        printf("updated %s: %s\n", ref, what);
        return 1;
    }
    if (!have_ref)
        return fail(t, "no golden %s (sltest --update %s blesses %s)", ref, t->name, img);
    if (S->compare(img, ref, g->fail, &r, err, sizeof err) != 0)
        return fail(t, "%s: %s", g->image, err);
    int over = (double)r.nfail > g->failpercent / 100.0 * (double)r.npixels;
    if (!over && r.maxerror <= g->max && r.rms <= g->rms)
        return 1;
    describe(what, sizeof what, &r, g);
    char diff[PATH_MAX * 2 + 16];
    snprintf(diff, sizeof diff, "%s.diff.exr", img);
    int wrote = S->difference(img, ref, diff, err, sizeof err) == 0;
    const char *broken[3];
    int nb = 0;
    if (over)
        broken[nb++] = "too many pixels over the threshold";
    if (r.maxerror > g->max)
        broken[nb++] = "max over its limit";
    if (r.rms > g->rms)
        broken[nb++] = "rms over its limit";
    char limits[256] = "";
    for (int i = 0; i < nb; i++)
        snprintf(limits + strlen(limits), sizeof limits - strlen(limits), "%s%s", i ? ", " : "",
                 broken[i]);
    return fail(t, "%s differs from %s: %s (%s); %s %s", g->image, ref, what, limits,
                wrote ? "difference image" : "no difference image:", wrote ? diff : err);
}

static void run_test(Sltest *S, Test *t)
{
    double t0 = now_seconds();
    StExpect e;
    t->ok = 0;
    char rel[PATH_MAX * 2];
    snprintf(rel, sizeof rel, "%s/%s", S->out, t->name);
    if (mkdirs(rel) != 0 || !realpath(rel, t->out)) {
        fail(t, "cannot make %s: %s", rel, strerror(errno));
        return;
    }
    clean_dir(t->out);
    if (st_read(t->path, &e, t->why, sizeof t->why) != 0) {
        st_free(&e);
        return;
    }
    StOptions o = {.incdir = SL_INCLUDE_DIR, .opt = -1, .slo_dir = t->out};
    StCompiled c;
    int ok = st_check(t->path, &e, &o, &c, t->why, sizeof t->why);
    if (ok && e.errors.len && (e.scene || e.goldens.len))
        ok = fail(t, "a test that expects a compile error can render nothing");
    if (ok && t->updating && e.goldens.len == 0)
        ok = fail(t, "--update: the test has no '// golden:' line");
    if (ok && e.scene)
        ok = render_scene(S, t, &e);
    else if (ok && e.goldens.len)
        ok = shade_grid(S, t, &e, &c);
    for (int i = 0; ok && i < e.goldens.len; i++)
        ok = golden(S, t, &e.goldens.data[i]);
    if (ok && e.ndirectives == 0)
        ok = fail(t, "no expectations (a comment such as \"// golden: IMAGE\"; sltest --help)");
    t->ok = ok;
    st_free(&e);
    t->seconds = now_seconds() - t0;
}

/* The reason in one line: its first line, and the next when the first
 * only introduces it (ends in ':', or the next is indented under it). */
static void one_line(const char *why, char *s, size_t n)
{
    const char *nl = strchr(why, '\n');
    size_t len = nl ? (size_t)(nl - why) : strlen(why);
    const char *next = nl ? nl + 1 : "";
    int indented = *next == ' ';
    while (*next == ' ')
        next++;
    const char *nl2 = strchr(next, '\n');
    size_t len2 = nl2 ? (size_t)(nl2 - next) : strlen(next);
    if (len && (why[len - 1] == ':' || indented) && len2)
        snprintf(s, n, "%.*s %.*s", (int)len, why, (int)len2, next);
    else
        snprintf(s, n, "%.*s", (int)len, why);
}

static void xml_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '&')
            fputs("&amp;", f);
        else if (c == '<')
            fputs("&lt;", f);
        else if (c == '>')
            fputs("&gt;", f);
        else if (c == '"')
            fputs("&quot;", f);
        else if (c < 0x20 && c != '\n' && c != '\t')
            fprintf(f, "&#x%x;", 0xfffd);
        else
            fputc(c, f);
    }
}

static int write_junit(const char *path, const Test *tests, int n, double seconds)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    int failed = 0;
    for (int i = 0; i < n; i++)
        failed += !tests[i].ok;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<testsuites name=\"sltest\" tests=\"%d\" failures=\"%d\" errors=\"0\" time=\"%.3f\">\n"
               "  <testsuite name=\"sltest\" tests=\"%d\" failures=\"%d\" errors=\"0\" skipped=\"0\" "
               "time=\"%.3f\">\n", n, failed, seconds, n, failed, seconds);
    for (int i = 0; i < n; i++) {
        const Test *t = &tests[i];
        fputs("    <testcase classname=\"", f);
        xml_text(f, t->dir);
        fputs("\" name=\"", f);
        xml_text(f, t->name);
        fputs("\" file=\"", f);
        xml_text(f, t->path);
        fprintf(f, "\" time=\"%.3f\"", t->seconds);
        if (t->ok) {
            fputs("/>\n", f);
            continue;
        }
        char line[1024];
        one_line(t->why, line, sizeof line);
        fputs(">\n      <failure message=\"", f);
        xml_text(f, line);
        fputs("\">", f);
        xml_text(f, t->why);
        fputs("</failure>\n    </testcase>\n", f);
    }
    fputs("  </testsuite>\n</testsuites>\n", f);
    return fclose(f) == 0 ? 0 : -1;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The .sl files of a folder, sorted, or the file itself. */
static int collect(const char *arg, Paths *paths)
{
    struct stat st;
    if (stat(arg, &st) != 0) {
        fprintf(stderr, "sltest: %s: %s\n", arg, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        SL_PUSH(*paths, sl_strdup(arg));
        return 0;
    }
    DIR *d = opendir(arg);
    if (!d) {
        fprintf(stderr, "sltest: %s: %s\n", arg, strerror(errno));
        return -1;
    }
    int first = paths->len;
    struct dirent *de;
    while ((de = readdir(d)) != NULL) {
        size_t n = strlen(de->d_name);
        if (n > 3 && strcmp(de->d_name + n - 3, ".sl") == 0) {
            char p[PATH_MAX * 2];
            size_t al = strlen(arg);
            snprintf(p, sizeof p, "%s%s%s", arg, al && arg[al - 1] == '/' ? "" : "/", de->d_name);
            SL_PUSH(*paths, sl_strdup(p));
        }
    }
    closedir(d);
    qsort(paths->data + first, (size_t)(paths->len - first), sizeof(char *), by_name);
    return 0;
}

int main(int argc, char **argv)
{
    Sltest S;
    memset(&S, 0, sizeof S);
    snprintf(S.out, sizeof S.out, "sltest-out");
    Paths paths = {0};
    int status = 0;
    for (int i = 1; i < argc && status == 0; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "-v")) {
            S.verbose = 1;
        } else if (!strcmp(a, "--out") || !strcmp(a, "--junit") || !strcmp(a, "--update")) {
            if (i + 1 >= argc || !argv[i + 1][0]) {
                fprintf(stderr, "sltest: '%s' needs %s\n", a, a[2] == 'u' ? "a test's name" : "a path");
                return 2;
            }
            const char *v = argv[++i];
            if (a[2] == 'o')
                snprintf(S.out, sizeof S.out, "%s", v);
            else if (a[2] == 'j')
                S.junit = v;
            else
                SL_PUSH(S.update, v);
        } else if (a[0] == '-') {
            fprintf(stderr, "sltest: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        } else if (collect(a, &paths) != 0) {
            status = 2;
        }
    }
    if (status == 0 && paths.len == 0) {
        usage(stderr);
        status = 2;
    }
    char self[PATH_MAX];
    ssize_t sl = readlink("/proc/self/exe", self, sizeof self - 1);
    if (status == 0 && sl <= 0) {
        fprintf(stderr, "sltest: cannot find its own folder (rendrib and slshade live beside it)\n");
        status = 2;
    }
    Test *tests = calloc((size_t)paths.len + 1, sizeof *tests);
    int n = 0;
    for (int i = 0; status == 0 && i < paths.len; i++) {
        Test *t = &tests[n];
        t->path = paths.data[i];
        char tmp[PATH_MAX];
        snprintf(tmp, sizeof tmp, "%s", t->path);
        snprintf(t->dir, sizeof t->dir, "%s", dirname(tmp));
        snprintf(tmp, sizeof tmp, "%s", t->path);
        char *base = basename(tmp);
        size_t bl = strlen(base);
        if (bl > 3 && strcmp(base + bl - 3, ".sl") == 0)
            base[bl - 3] = 0;
        snprintf(t->name, sizeof t->name, "%s", base);
        for (int j = 0; j < n; j++)
            if (strcmp(tests[j].name, t->name) == 0) {
                fprintf(stderr, "sltest: %s and %s are both test '%s' (they would share %s/%s)\n",
                        tests[j].path, t->path, t->name, S.out, t->name);
                status = 2;
            }
        int wanted = S.update.len == 0;
        for (int j = 0; j < S.update.len; j++)
            if (strcmp(S.update.data[j], t->name) == 0)
                wanted = t->updating = 1;
        n += wanted;
    }
    for (int j = 0; status == 0 && j < S.update.len; j++) {
        int found = 0;
        for (int i = 0; i < n; i++)
            found |= strcmp(tests[i].name, S.update.data[j]) == 0;
        if (!found) {
            fprintf(stderr, "sltest: --update %s: no test of that name among those given\n",
                    S.update.data[j]);
            status = 2;
        }
    }
    if (status == 0) {
        self[sl] = 0;
        snprintf(S.bindir, sizeof S.bindir, "%s", dirname(self));
        double t0 = now_seconds();
        int failed = 0;
        for (int i = 0; i < n; i++) {
            Test *t = &tests[i];
            run_test(&S, t);
            failed += !t->ok;
            if (t->ok) {
                printf("PASS %s\n", t->name);
            } else {
                char line[1024];
                one_line(t->why, line, sizeof line);
                printf("FAIL %s: %s\n", t->name, line);
                if (S.verbose)
                    for (const char *p = t->why; *p;) {
                        const char *nl = strchr(p, '\n');
                        int len = nl ? (int)(nl - p) : (int)strlen(p);
                        printf("  %.*s\n", len, p);
                        p += len + (nl != NULL);
                    }
            }
            fflush(stdout);
        }
        printf("%d passed, %d failed\n", n - failed, failed);
        status = failed ? 1 : 0;
        if (S.junit && write_junit(S.junit, tests, n, now_seconds() - t0) != 0) {
            fprintf(stderr, "sltest: cannot write %s: %s\n", S.junit, strerror(errno));
            status = 2;
        }
    }
    for (int i = 0; i < paths.len; i++)
        sl_free(paths.data[i]);
    SL_BUF_FREE(paths);
    SL_BUF_FREE(S.update);
    free(tests);
    bridge_close(S.bridge);
    return status;
}
