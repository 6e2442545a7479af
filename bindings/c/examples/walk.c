/* walk.c: the libcpgwalk example. Runs a scenario through the C ABI, sampling rows exactly as
 * `cpgwalk run` does, and compares every value bit for bit with the trajectory.csv that
 * `cpgwalk run` wrote for the same scenario; with THREADS > 1 the same walk runs in that many
 * threads at once, one handle each. Then shows a live change, a push, the gait numbers and the
 * skeleton pose, and a few errors.
 *
 *   walk SCENARIO.toml TRAJECTORY.csv [THREADS]
 *
 * Exit 0 when every row of every thread is bit-identical, 1 otherwise, 2 for bad arguments.
 * Built and run by `make test-c` (docs/c-api.md). */
#include "cpgwalk.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_THREADS 16

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) { free(s); s = NULL; }
    if (s) s[n] = 0;
    fclose(f);
    return s;
}

/* trajectory.csv: a header of column names, then rows; `stance` is written as l/r. */
typedef struct {
    char **names;
    size_t cols, rows;
    double *data;
} Table;

static int parse_csv(char *text, Table *t) {
    char *line = strtok(text, "\n");
    if (!line) return -1;
    t->cols = 1;
    for (char *c = line; *c; c++) t->cols += *c == ',';
    t->names = calloc(t->cols, sizeof *t->names);
    size_t j = 0;
    for (char *p = line, *q; j < t->cols; p = q + 1, j++) {
        q = strchr(p, ',');
        if (!q) q = p + strlen(p);
        *q = 0;
        t->names[j] = p;
    }
    size_t cap = 1024;
    t->data = malloc(cap * t->cols * sizeof *t->data);
    t->rows = 0;
    while ((line = strtok(NULL, "\n"))) {
        if (t->rows == cap) t->data = realloc(t->data, (cap *= 2) * t->cols * sizeof *t->data);
        double *row = t->data + t->rows * t->cols;
        char *p = line;
        for (j = 0; j < t->cols; j++) {
            char *end;
            if (*p == 'l' || *p == 'r') { row[j] = *p == 'r'; end = p + 1; }
            else row[j] = strtod(p, &end); /* correctly rounded: the shortest form reads back exactly */
            if (end == p || (*end != ',' && *end != 0)) return -1;
            p = end + 1;
        }
        t->rows++;
    }
    return 0;
}

typedef struct {
    const char *toml;
    const Table *want;
    size_t rows, mismatches;
    char error[512];
} Job;

/* One walk through the C ABI, compared row by row with the table. */
static void *walk(void *arg) {
    Job *job = arg;
    CpgwalkSim *sim = cpgwalk_sim_new(job->toml, job->error, sizeof job->error);
    if (!sim) return NULL;
    size_t w = cpgwalk_sim_columns(sim);
    if (w != job->want->cols) {
        snprintf(job->error, sizeof job->error, "%zu columns, trajectory.csv has %zu", w, job->want->cols);
        cpgwalk_sim_free(sim);
        return NULL;
    }
    for (size_t j = 0; j < w; j++) {
        if (strcmp(cpgwalk_sim_column_name(sim, j), job->want->names[j]) != 0) {
            snprintf(job->error, sizeof job->error, "column %zu is %s, trajectory.csv has %s", j, cpgwalk_sim_column_name(sim, j), job->want->names[j]);
            cpgwalk_sim_free(sim);
            return NULL;
        }
    }
    double *row = malloc(w * sizeof *row);
    uint64_t n = cpgwalk_sim_total_steps(sim), every = cpgwalk_sim_sample_every(sim);
    for (uint64_t k = 0; k <= n; k++) {
        if (k > 0 && cpgwalk_sim_step(sim, 1) != CPGWALK_OK) {
            snprintf(job->error, sizeof job->error, "step %llu: %s", (unsigned long long)k, cpgwalk_sim_last_error(sim));
            break;
        }
        if (k % every != 0) continue;
        if (cpgwalk_sim_row(sim, row, w) != CPGWALK_OK || job->rows >= job->want->rows) { job->mismatches++; break; }
        if (memcmp(row, job->want->data + job->rows * w, w * sizeof *row) != 0) job->mismatches++;
        job->rows++;
    }
    free(row);
    cpgwalk_sim_free(sim);
    return NULL;
}

/* The value of column `name` in `row` (NaN if there is no such column): columns by name. */
static double value(CpgwalkSim *sim, const double *row, const char *name) {
    ptrdiff_t i = cpgwalk_sim_column_index(sim, name);
    return i < 0 ? NAN : row[i];
}

/* The index of joint `name`, or -1. */
static ptrdiff_t joint(CpgwalkSim *sim, const char *name) {
    for (size_t i = 0; i < cpgwalk_sim_joints(sim); i++)
        if (strcmp(cpgwalk_sim_joint_name(sim, i), name) == 0) return (ptrdiff_t)i;
    return -1;
}

/* The foot bones against the row: with feet (heel apart from toe) LeftFoot is at the ankle and
 * LeftToeBase at the toe, as in the BVH and glb exports; with point feet LeftFoot is at the toe
 * and there is no LeftToeBase. Within 1e-9 m in Z and Y (simulation x -> Z, y -> Y). */
static int check_feet(CpgwalkSim *sim, const double *row) {
    size_t nj = cpgwalk_sim_joints(sim);
    ptrdiff_t foot = joint(sim, "LeftFoot"), toe = joint(sim, "LeftToeBase");
    int feet = value(sim, row, "heel_l_x") != value(sim, row, "toe_l_x") || value(sim, row, "heel_l_y") != value(sim, row, "toe_l_y");
    double *p = malloc(3 * nj * sizeof *p), worst = 0;
    int bad = foot < 0 || (feet != (toe >= 0)) || cpgwalk_sim_joint_positions(sim, p, 3 * nj) != CPGWALK_OK;
    struct { ptrdiff_t joint; const char *x, *y; } pairs[2] = {{foot, feet ? "ankle_l_x" : "toe_l_x", feet ? "ankle_l_y" : "toe_l_y"}, {toe, "toe_l_x", "toe_l_y"}};
    for (int k = 0; k < 1 + feet && !bad; k++) {
        double dz = p[3 * pairs[k].joint + 2] - value(sim, row, pairs[k].x), dy = p[3 * pairs[k].joint + 1] - value(sim, row, pairs[k].y);
        double d = dz < 0 ? -dz : dz;
        d = dy > d ? dy : -dy > d ? -dy : d;
        bad |= !(d <= 1e-9); /* NaN fails too */
        worst = d > worst ? d : worst;
    }
    printf("  %s: %zu joints, LeftFoot%s within %.1e m of the row's points\n", feet ? "feet" : "point feet", nj, feet ? " (ankle) and LeftToeBase (toe)" : " (toe)", worst);
    free(p);
    return bad;
}

/* Live control, the pose, and errors coming back as codes and messages. */
static int tour(const char *toml) {
    char err[256];
    int bad = 0;
    CpgwalkSim *sim = cpgwalk_sim_new(toml, err, sizeof err);
    if (!sim) return 1;
    if (cpgwalk_sim_is_walker(sim)) {
        cpgwalk_sim_step(sim, 3000);
        if (cpgwalk_sim_set_control(sim, "manual", err, sizeof err) != CPGWALK_OK) printf("  control: %s\n", err);
        if (cpgwalk_sim_set(sim, "hips", "c", 1.6, err, sizeof err) != CPGWALK_OK) printf("  set: %s\n", err);
        if (cpgwalk_sim_push(sim, "LH", 0.5, 0.1, err, sizeof err) != CPGWALK_OK) printf("  push: %s\n", err);
        cpgwalk_sim_step(sim, 2000);
        CpgwalkGaitStats g;
        cpgwalk_sim_gait_stats(sim, &g);
        size_t nj = cpgwalk_sim_joints(sim);
        double root[3], *q = malloc(4 * nj * sizeof *q);
        bad |= cpgwalk_sim_pose(sim, root, q, 4 * nj) != CPGWALK_OK;
        double *row = malloc(cpgwalk_sim_columns(sim) * sizeof *row);
        ptrdiff_t hip_x = cpgwalk_sim_column_index(sim, "hip_x"); /* by name, never a fixed index */
        bad |= hip_x < 0 || cpgwalk_sim_row(sim, row, cpgwalk_sim_columns(sim)) != CPGWALK_OK;
        bad |= check_feet(sim, row);
        printf("  t = %.3f s: hip_x = %.3f m, %.1f steps/min, %.2f m/s; %zu joints, %s at (%.3f, %.3f, %.3f) m, %s q = (%.4f, %.4f, %.4f, %.4f)\n",
               cpgwalk_sim_time(sim), hip_x < 0 ? 0.0 : row[hip_x], g.cadence, g.speed, nj, cpgwalk_sim_joint_name(sim, 0), root[0], root[1], root[2],
               cpgwalk_sim_joint_name(sim, 1), q[4], q[5], q[6], q[7]);
        free(q);
        free(row);
    }
    int rc = cpgwalk_sim_set(sim, "*", "T1", -1.0, err, sizeof err);
    printf("  set T1 = -1 -> %d: %s\n", rc, err);
    bad |= rc != CPGWALK_ERR_INVALID;
    rc = cpgwalk_sim_set(sim, "*", "\xc3", 1.0, err, sizeof err);
    printf("  invalid UTF-8 -> %d: %s\n", rc, err);
    bad |= rc != CPGWALK_ERR_UTF8;
    rc = cpgwalk_sim_set(sim, NULL, "c", 1.0, err, sizeof err);
    bad |= rc != CPGWALK_ERR_NULL;
    bad |= cpgwalk_sim_step(NULL, 1) != CPGWALK_ERR_NULL;
    bad |= cpgwalk_sim_new("duration = \"long\"", err, sizeof err) != NULL;
    printf("  bad scenario -> NULL: %s\n", err);
    cpgwalk_sim_free(sim);
    return bad;
}

int main(int argc, char **argv) {
    if (argc < 3 || argc > 4) {
        fprintf(stderr, "usage: %s SCENARIO.toml TRAJECTORY.csv [THREADS]\n", argv[0]);
        return 2;
    }
    int threads = argc == 4 ? atoi(argv[3]) : 1;
    char *toml = read_file(argv[1]), *csv = read_file(argv[2]);
    Table want;
    if (threads < 1 || threads > MAX_THREADS || !toml || !csv || parse_csv(csv, &want) != 0) {
        fprintf(stderr, "%s: bad arguments (THREADS 1..%d, readable files, a trajectory.csv)\n", argv[0], MAX_THREADS);
        return 2;
    }
    printf("libcpgwalk %s: %s, %d thread(s)\n", cpgwalk_version(), argv[1], threads);
    Job jobs[MAX_THREADS];
    pthread_t tid[MAX_THREADS];
    for (int i = 0; i < threads; i++) {
        jobs[i] = (Job){ .toml = toml, .want = &want };
        pthread_create(&tid[i], NULL, walk, &jobs[i]);
    }
    int failed = 0;
    for (int i = 0; i < threads; i++) {
        pthread_join(tid[i], NULL);
        const Job *j = &jobs[i];
        int ok = j->error[0] == 0 && j->mismatches == 0 && j->rows == want.rows;
        printf("  thread %d: %zu of %zu rows x %zu columns, %zu differ%s%s: %s\n", i, j->rows, want.rows, want.cols,
               j->mismatches, j->error[0] ? ", " : "", j->error, ok ? "bit-identical" : "FAILED");
        failed |= !ok;
    }
    failed |= tour(toml);
    printf("%s\n", failed ? "FAILED" : "ok");
    free(want.names);
    free(want.data);
    free(toml);
    free(csv);
    return failed;
}
