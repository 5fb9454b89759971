/*
 * fig11.c -- a hand-written C port of drillsim's integrator core, for benchmarking.
 *
 * This is the SAME scheme as drillsim.kernel.run for the full model (2.10)-(2.12)
 * (the FULL branch of kernel.run; the other models of the kernel are not ported),
 * written out operation by operation so that, compiled without floating-point
 * contraction, it reproduces drillsim's numbers bit for bit.  It has to follow
 * kernel.py and history.py: benchmarks/bench_integrator.py compares the two on every
 * run (std_dphi and every work counter) and says so in docs/performance.md when
 * they part.  The scheme:
 *
 *   - fixed-step classical RK4 on the grid t_k = k dt, with the delayed state looked
 *     up in the history at each of the three later stages and at the step end
 *     (4 lookups per step; the end lookup is reused as stage 1 of the next step);
 *   - the history: a ring buffer of Hermite anchors (t, Theta, u, u', phi, phi'),
 *     a cursor walk to find the segment holding Theta - 2 pi / n, a safeguarded
 *     Newton inverse of the Hermite cubic Theta(s), trimming of unreachable anchors,
 *     capacity doubling;
 *   - the Filippov modes slip-down / slip-up / axial stick / torsional stick, the
 *     same event functions, Illinois location on the actual RK4 sub-step to the
 *     time tolerance dt**5 (computed as numba does, (dt*dt)^2 * dt), the same mode
 *     switching and velocity projection;
 *   - the breakpoint ring buffer (past switches seen through the delay);
 *   - the torsional stick solved exactly.
 *
 * No samples are recorded (drillsim's record_every=0); only the running integrals
 * and the counters are kept.  The initial history and state are those of
 * drillsim.simulate with its defaults: nominal drilling on tau <= 0 and the rotary
 * kick phi'(0) = dphi0.
 *
 * Two details that matter for the work counters (both in drillsim since the commit
 * "Kernel speed"): the Newton inverse of Theta accepts an update that lands exactly on
 * a bracket end (the bracket test is strict: snew < lo || snew > hi), and the Illinois
 * iteration stops as soon as the event function is exactly 0.0 at the new far end.
 *
 * Usage:  fig11 n psi beta lam W0 omega0 dt t_end [dphi0 [repeats]]
 *         (dphi0 defaults to 1e-3 omega0, repeats to 1)
 * Prints one JSON object: std_dphi, the counters, the final state and the wall time
 * of the integration loop (clock_gettime(CLOCK_MONOTONIC), best over the repeats).
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { SLIP_DOWN, SLIP_UP, AXIAL_STICK, TORSIONAL_STICK };
enum { EV_AXIAL_STICK = 1, EV_SLIP_DOWN, EV_SLIP_UP, EV_TORSIONAL_STICK, EV_TORSIONAL_SLIP,
       EV_BOUNCE, EV_BREAKPOINT, EV_ANGLE_STOP, NEV_KINDS };
enum { RUNNING, FINISHED, BOUNCED, STOPPED, FAIL_HISTORY, FAIL_ZENO, FAIL_NONFINITE };
enum { C_T, C_THETA, C_U, C_DU, C_PHI, C_DPHI, NCOL };
#define NSTATE 6
#define NSLOT 6
#define MAX_SWITCHES_PER_STEP 64
#define PI 3.14159265358979323846   /* rounds to Python's math.pi */

static const char *STATUS_NAMES[] = {"running", "finished", "bounced", "stopped",
                                     "failed_history", "failed_zeno", "failed_nonfinite"};
static const char *EVENT_NAMES[] = {"", "axial_stick", "slip_down", "slip_up",
                                    "torsional_stick", "torsional_slip", "bounce",
                                    "breakpoint", "revolutions"};

typedef struct {
    double n, psi, beta, lam, W0, omega0, v0, kappa, dtheta, d0;
} Par;

/* history ring buffer: rows of NCOL doubles, logical index 0 = oldest anchor */
typedef struct {
    double *H;
    long cap, head, count, cursor;
} Hist;

/* breakpoint ring buffer (delay keys of past switches) */
typedef struct {
    double *B;
    long cap, head, count;
} Bps;

typedef struct {
    double t, t_axial, t_torsional, t_bounce, texit, nD_frozen;
    double y[NSTATE];
    long k, steps, rhs, switches, breakpoints, locate_iters, nev;
    long ev_kind[NEV_KINDS];
    int mode, status;
} State;

/* ---------------------------------------------------------------- history */

static void hist_push(Hist *hs, double t, double theta, double u, double du, double phi,
                      double dphi)
{
    long cap = hs->cap, head = hs->head, count = hs->count;
    if (count == cap) {
        double *G = malloc(sizeof(double) * NCOL * 2 * cap);
        if (!G) { fprintf(stderr, "out of memory\n"); exit(2); }
        for (long i = 0; i < count; i++)
            memcpy(G + NCOL * i, hs->H + NCOL * ((head + i) % cap), sizeof(double) * NCOL);
        free(hs->H);
        hs->H = G;
        cap = 2 * cap;
        head = 0;
        hs->cap = cap;
        hs->head = 0;
    }
    double *r = hs->H + NCOL * ((head + count) % cap);
    r[C_T] = t;
    r[C_THETA] = theta;
    r[C_U] = u;
    r[C_DU] = du;
    r[C_PHI] = phi;
    r[C_DPHI] = dphi;
    hs->count = count + 1;
}

static void hist_trim(Hist *hs, int key, double oldest_needed)
{
    long cap = hs->cap, head = hs->head, count = hs->count, dropped = 0;
    while (count >= 4 && hs->H[NCOL * ((head + 2) % cap) + key] < oldest_needed) {
        head = (head + 1) % cap;
        count -= 1;
        dropped += 1;
    }
    hs->head = head;
    hs->count = count;
    long c = hs->cursor - dropped;
    hs->cursor = c > 0 ? c : 0;
}

/* physical row starting the segment holding key == a; -1 before, -2 after the buffer */
static long hist_locate(Hist *hs, int key, double a)
{
    const double *H = hs->H;
    long cap = hs->cap, head = hs->head, count = hs->count, c = hs->cursor;
    if (c > count - 2)
        c = count - 2;
    while (c > 0 && H[NCOL * ((head + c) % cap) + key] > a)
        c -= 1;
    while (c < count - 2 && H[NCOL * ((head + c + 1) % cap) + key] <= a)
        c += 1;
    hs->cursor = c;
    long r0 = (head + c) % cap;
    if (H[NCOL * r0 + key] > a)
        return -1;
    if (H[NCOL * ((r0 + 1) % cap) + key] < a)
        return -2;
    return r0;
}

static inline double hermite(double y0, double y1, double m0, double m1, double h, double s)
{
    double s2 = s * s;
    double s3 = s2 * s;
    return ((2.0 * s3 - 3.0 * s2 + 1.0) * y0 + (s3 - 2.0 * s2 + s) * h * m0
            + (3.0 * s2 - 2.0 * s3) * y1 + (s3 - s2) * h * m1);
}

/* work counters of the Newton inverse (reported, not part of the scheme) */
static long newton_calls = 0, newton_iters = 0;

static double invert_theta(const Hist *hs, long r0, double omega0, double a)
{
    const double *H = hs->H;
    long r1 = (r0 + 1) % hs->cap;
    const double *A = H + NCOL * r0, *B = H + NCOL * r1;
    double th0 = A[C_THETA];
    double dth = B[C_THETA] - th0;
    if (dth <= 0.0)
        return 1.0;
    double h = B[C_T] - A[C_T];
    double m0 = h * (omega0 + A[C_DPHI]);
    double m1 = h * (omega0 + B[C_DPHI]);
    double target = a - th0;
    double lo = 0.0, hi = 1.0;
    newton_calls += 1;
    double s = target / dth;
    for (int it = 0; it < 50; it++) {
        newton_iters += 1;
        double s2 = s * s;
        double f = dth * (3.0 * s2 - 2.0 * s2 * s) + m0 * (s2 * s - 2.0 * s2 + s)
                   + m1 * (s2 * s - s2) - target;
        if (f < 0.0)
            lo = s;
        else
            hi = s;
        double df = dth * (6.0 * s - 6.0 * s2) + m0 * (3.0 * s2 - 4.0 * s + 1.0)
                    + m1 * (3.0 * s2 - 2.0 * s);
        double step = df > 0.0 ? f / df : 0.0;
        double snew = s - step;
        /* strict test: a Newton update that lands on the bracket end it came from
           (f == 0, or a step below half an ulp) has converged and is kept */
        if (df <= 0.0 || snew < lo || snew > hi)
            snew = 0.5 * (lo + hi);
        if (fabs(snew - s) <= 1e-15)
            return snew;
        s = snew;
    }
    return s;
}

/* n Delta at (u, phi, theta); returns 0 and sets *ok = 0 when out of the history */
static inline double delayed(Hist *hs, const Par *p, double u, double phi, double theta,
                             int *ok)
{
    double a = theta - p->dtheta;
    long r0 = hist_locate(hs, C_THETA, a);
    if (r0 < 0) {
        *ok = 0;
        return 0.0;
    }
    const double *A = hs->H + NCOL * r0, *B = hs->H + NCOL * ((r0 + 1) % hs->cap);
    double s = invert_theta(hs, r0, p->omega0, a);
    double h = B[C_T] - A[C_T];
    double u_d = hermite(A[C_U], B[C_U], A[C_DU], B[C_DU], h, s);
    double phi_d = hermite(A[C_PHI], B[C_PHI], A[C_DPHI], B[C_DPHI], h, s);
    *ok = 1;
    return p->n * ((u - u_d) - p->kappa * (phi - phi_d));
}

/* ---------------------------------------------------------------- model */

static inline double friction_g(int mode, double nD, double lam)
{
    if (mode == SLIP_DOWN)
        return 0.0;
    if (mode == SLIP_UP)
        return 1.0;
    if (lam > 0.0) {
        double g = nD / lam;
        if (g < 0.0)
            return 0.0;
        if (g > 1.0)
            return 1.0;
        return g;
    }
    return 0.0;
}

static inline void rhs(int mode, const Par *p, const double *y, double nD, double *dy)
{
    double lam = p->lam;
    double g = friction_g(mode, nD, lam);
    if (mode == AXIAL_STICK) {
        dy[0] = -p->v0;
        dy[1] = 0.0;
    } else {
        dy[0] = y[1];
        dy[1] = p->psi * (lam * g - nD);
    }
    dy[2] = y[3];
    dy[3] = -y[2] - nD + p->beta * lam * g;
    dy[4] = y[3] * y[3];
    dy[5] = g;
}

static inline double theta_of(const Par *p, double t, const double *y)
{
    return p->omega0 * t + y[2];
}

/* one RK4 step of length h from (t, y); returns ok, *nD_end = n Delta at the end */
static int rk4(Hist *hs, const Par *p, int mode, double t, const double *y, double nD0,
               double h, double *yout, double *nD_end, State *st)
{
    double k1[NSTATE], k2[NSTATE], k3[NSTATE], k4[NSTATE], ytmp[NSTATE];
    int ok;
    double nD;
    rhs(mode, p, y, nD0, k1);
    for (int i = 0; i < NSTATE; i++)
        ytmp[i] = y[i] + 0.5 * h * k1[i];
    nD = delayed(hs, p, ytmp[0], ytmp[2], theta_of(p, t + 0.5 * h, ytmp), &ok);
    if (!ok)
        return 0;
    rhs(mode, p, ytmp, nD, k2);
    for (int i = 0; i < NSTATE; i++)
        ytmp[i] = y[i] + 0.5 * h * k2[i];
    nD = delayed(hs, p, ytmp[0], ytmp[2], theta_of(p, t + 0.5 * h, ytmp), &ok);
    if (!ok)
        return 0;
    rhs(mode, p, ytmp, nD, k3);
    for (int i = 0; i < NSTATE; i++)
        ytmp[i] = y[i] + h * k3[i];
    nD = delayed(hs, p, ytmp[0], ytmp[2], theta_of(p, t + h, ytmp), &ok);
    if (!ok)
        return 0;
    rhs(mode, p, ytmp, nD, k4);
    for (int i = 0; i < NSTATE; i++)
        yout[i] = y[i] + h * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
    st->rhs += 4;
    nD = delayed(hs, p, yout[0], yout[2], theta_of(p, t + h, yout), &ok);
    if (!ok)
        return 0;
    *nD_end = nD;
    return 1;
}

/* slots: 0 axial surface, 1 axial-stick upper bound, 2 Theta' = 0, 3 bounce,
   4 delayed breakpoint, 5 angle stop; positive inside the mode, +inf inactive */
static inline void event_values(int mode, const Par *p, double t, const double *y, double nD,
                                double bp_key, double theta_stop, double *e)
{
    for (int i = 0; i < NSLOT; i++)
        e[i] = INFINITY;
    if (mode == SLIP_DOWN)
        e[0] = y[1] + p->v0;
    else if (mode == SLIP_UP)
        e[0] = -(y[1] + p->v0);
    else if (mode == AXIAL_STICK) {
        e[0] = nD;
        e[1] = p->lam - nD;
    }
    if (mode != TORSIONAL_STICK) {
        e[2] = y[3] + p->omega0;
        if (mode != AXIAL_STICK)
            e[3] = p->d0 + nD;
    }
    double theta = theta_of(p, t, y);
    if (bp_key == bp_key)
        e[4] = bp_key - (theta - p->dtheta);
    if (theta_stop < INFINITY)
        e[5] = theta_stop - theta;
}

static inline int axial_mode_at_rest(double nD, double lam)
{
    if (nD < 0.0)
        return SLIP_DOWN;
    if (nD > lam)
        return SLIP_UP;
    return AXIAL_STICK;
}

/* Illinois iteration on the event `slot` of the RK4 sub-step; returns ok,
   *th_out = step fraction just past the crossing, yhi/nD_hi the state there */
static int locate_event(Hist *hs, const Par *p, int mode, double t, const double *y, double nD0,
                        double h, int slot, double e0, double e1, double theta_tol,
                        double bp_key, double theta_stop, double *yhi, double *th_out,
                        double *nD_hi_out, State *st)
{
    double lo = 0.0, hi = 1.0, elo = e0, ehi = e1;
    int side = 0, have_hi = 0;
    double nD_hi = 0.0;
    double ytry[NSTATE], ev[NSLOT];
    for (int it = 0; it < 100; it++) {
        if (hi - lo <= theta_tol && have_hi)
            break;
        double th;
        if (elo - ehi > 0.0)
            th = lo + (hi - lo) * elo / (elo - ehi);
        else
            th = 0.5 * (lo + hi);
        if (!(lo < th && th < hi))
            th = 0.5 * (lo + hi);
        if (hi - lo <= theta_tol)
            th = hi;
        double nDt;
        if (!rk4(hs, p, mode, t, y, nD0, th * h, ytry, &nDt, st))
            return 0;
        st->locate_iters += 1;
        event_values(mode, p, t + th * h, ytry, nDt, bp_key, theta_stop, ev);
        double et = ev[slot];
        if (et > 0.0) {
            lo = th;
            elo = et;
            if (side == -1)
                ehi *= 0.5;
            side = -1;
        } else {
            hi = th;
            ehi = et;
            nD_hi = nDt;
            memcpy(yhi, ytry, sizeof ytry);
            have_hi = 1;
            if (et == 0.0)
                break;      /* exactly on the surface */
            if (side == 1)
                elo *= 0.5;
            side = 1;
        }
    }
    *th_out = hi;
    *nD_hi_out = nD_hi;
    return 1;
}

/* end of a torsional stick entered at (t, y): Theta and X frozen, phi falls at omega0 */
static inline double torsional_stick_exit(const Par *p, double t, const double *y, double nD)
{
    double lam = p->lam;
    double reaction = -nD + p->beta * lam * friction_g(AXIAL_STICK, nD, lam);
    double wait = (y[2] - reaction) / p->omega0;
    return t + (wait > 0.0 ? wait : 0.0);
}

/* ---------------------------------------------------------------- breakpoints */

static void bp_push(Bps *b, double key)
{
    long cap = b->cap, head = b->head, count = b->count;
    if (count > 0 && b->B[(head + count - 1) % cap] == key)
        return;
    if (count == cap) {
        double *G = malloc(sizeof(double) * 2 * cap);
        if (!G) { fprintf(stderr, "out of memory\n"); exit(2); }
        for (long i = 0; i < count; i++)
            G[i] = b->B[(head + i) % cap];
        free(b->B);
        b->B = G;
        cap = 2 * cap;
        head = 0;
        b->cap = cap;
        b->head = 0;
    }
    b->B[(head + count) % cap] = key;
    b->count = count + 1;
}

static inline double bp_next(const Bps *b)
{
    return b->count == 0 ? NAN : b->B[b->head];
}

static inline void bp_pop_passed(Bps *b, double delayed_key)
{
    while (b->count > 0 && b->B[b->head] <= delayed_key) {
        b->head = (b->head + 1) % b->cap;
        b->count -= 1;
    }
}

static void add_event(State *st, int kind)
{
    st->nev += 1;
    st->ev_kind[kind] += 1;
}

/* ---------------------------------------------------------------- the driver */

static void run(const Par *p, State *st, Hist *hs, Bps *bp, double dt, double t_end,
                double theta_stop)
{
    double y1[NSTATE], yhi[NSTATE], ev0[NSLOT], ev1[NSLOT];
    double *y = st->y;
    double t = st->t;
    const double grid0 = 0.0;
    int mode = st->mode;
    long k = st->k;
    const double omega0 = p->omega0, v0 = p->v0, lam = p->lam, dtheta = p->dtheta;
    double dt2 = dt * dt;
    const double tol_t = dt2 * dt2 * dt;   /* numba's dt ** 5 */
    int ok;
    double nD = delayed(hs, p, y[0], y[2], theta_of(p, t, y), &ok);
    if (!ok) {
        st->status = FAIL_HISTORY;
        return;
    }
    if (mode == TORSIONAL_STICK)
        nD = st->nD_frozen;
    int status = RUNNING;

    while (status == RUNNING) {
        double t_target = grid0 + (double)(k + 1) * dt;
        int on_grid = 1;
        if (t_target > t_end - 1e-9 * dt) {
            on_grid = t_target <= t_end;
            t_target = t_end;
        }
        int switches = 0;
        for (;;) {
            double h = t_target - t;
            if (mode == TORSIONAL_STICK) {
                double t_exit = st->texit;
                double t_to = t_exit < t_target ? t_exit : t_target;
                double dts = t_to - t;
                y[0] -= v0 * dts;
                y[2] -= omega0 * dts;
                y[4] += omega0 * omega0 * dts;
                y[5] += friction_g(AXIAL_STICK, nD, lam) * dts;
                st->t_torsional += dts;
                t = t_to;
                if (t_exit > t_target)
                    break;
                mode = axial_mode_at_rest(nD, lam);
                st->texit = INFINITY;
                hist_push(hs, t, theta_of(p, t, y), y[0], y[1], y[2], y[3]);
                add_event(st, EV_TORSIONAL_SLIP);
                st->switches += 1;
                if (t < t_target)
                    continue;
                break;
            }

            double bp_key = bp_next(bp);
            event_values(mode, p, t, y, nD, bp_key, theta_stop, ev0);
            double nD1;
            if (!rk4(hs, p, mode, t, y, nD, h, y1, &nD1, st)) {
                status = FAIL_HISTORY;
                break;
            }
            event_values(mode, p, t + h, y1, nD1, bp_key, theta_stop, ev1);
            int slot = -1;
            double th_best = 2.0, nD_best = 0.0;
            for (int i = 0; i < NSLOT; i++) {
                if (ev1[i] <= 0.0 && (ev0[i] > 0.0 || ev1[i] < ev0[i])) {
                    double th, nDi;
                    if (ev0[i] <= 0.0) {
                        th = 0.0;
                        nDi = nD;
                        memcpy(yhi, y, sizeof yhi);
                    } else {
                        double theta_tol = tol_t / h;
                        if (theta_tol < 4e-16)
                            theta_tol = 4e-16;
                        if (!locate_event(hs, p, mode, t, y, nD, h, i, ev0[i], ev1[i],
                                          theta_tol, bp_key, theta_stop, yhi, &th, &nDi, st)) {
                            status = FAIL_HISTORY;
                            break;
                        }
                    }
                    if (th < th_best) {
                        th_best = th;
                        slot = i;
                        nD_best = nDi;
                        memcpy(y1, yhi, sizeof y1);
                    }
                }
            }
            if (status != RUNNING)
                break;
            if (slot < 0) {
                if (mode == AXIAL_STICK)
                    st->t_axial += h;
                memcpy(y, y1, sizeof y1);
                t = t_target;
                nD = nD1;
                st->steps += 1;
                double theta = theta_of(p, t, y);
                hist_push(hs, t, theta, y[0], y[1], y[2], y[3]);
                hist_trim(hs, C_THETA, theta_of(p, t, y) - dtheta);
                if (!(y[1] == y[1] && y[3] == y[3] && fabs(y[0]) < 1e300
                      && fabs(y[2]) < 1e300))
                    status = FAIL_NONFINITE;
                break;
            }

            /* a switch inside the step: advance to it */
            st->steps += 1;
            switches += 1;
            double t_ev = th_best >= 1.0 ? t_target : t + th_best * h;
            if (mode == AXIAL_STICK)
                st->t_axial += t_ev - t;
            memcpy(y, y1, sizeof y1);
            nD = nD_best;
            t = t_ev;
            double theta = theta_of(p, t, y);
            hist_push(hs, t, theta, y[0], y[1], y[2], y[3]);
            int kind = 0;
            if (slot == 4) {
                st->breakpoints += 1;
                bp_pop_passed(bp, theta - dtheta);
                kind = EV_BREAKPOINT;
            } else if (slot == 5) {
                kind = EV_ANGLE_STOP;
                status = FINISHED;
            } else if (slot == 3) {
                kind = EV_BOUNCE;
                st->t_bounce = t;
                status = BOUNCED;
            } else if (slot == 2) {
                kind = EV_TORSIONAL_STICK;
                mode = TORSIONAL_STICK;
                y[3] = -omega0;
                y[1] = -v0;
                hist_push(hs, t, theta, y[0], y[1], y[2], y[3]);
                st->texit = torsional_stick_exit(p, t, y, nD);
                st->nD_frozen = nD;
            } else {
                int nw;
                if (mode == AXIAL_STICK) {
                    nw = slot == 0 ? SLIP_DOWN : SLIP_UP;
                } else {
                    nw = axial_mode_at_rest(nD, lam);
                    if (nw == mode || nw == AXIAL_STICK)
                        y[1] = -v0;
                }
                if (nw == AXIAL_STICK)
                    kind = EV_AXIAL_STICK;
                else if (nw == SLIP_DOWN)
                    kind = EV_SLIP_DOWN;
                else
                    kind = EV_SLIP_UP;
                mode = nw;
            }
            if (kind != EV_BREAKPOINT) {
                st->switches += 1;
                bp_push(bp, theta);
                if (kind != EV_ANGLE_STOP)
                    add_event(st, kind);
            }
            if (status != RUNNING)
                break;
            if (switches > MAX_SWITCHES_PER_STEP) {
                status = FAIL_ZENO;
                break;
            }
            if (t >= t_target)
                break;
        }
        if (status != RUNNING)
            break;
        if (on_grid)
            k += 1;   /* a grid step done (a last partial step to t_end is not one) */
        if (t >= t_end)
            status = FINISHED;
    }
    st->t = t;
    st->k = k;
    st->mode = mode;
    st->status = status;
}

/* drillsim.simulate's defaults: nominal history through (0, 0), kick dphi0 */
static void setup(const Par *p, double dphi0, State *st, Hist *hs, Bps *bp)
{
    const double two_pi = 2.0 * PI;
    double tau_n0 = two_pi / (p->n * p->omega0);
    double span = 2.0 * tau_n0;
    double u0 = 0.0, du0 = 0.0, phi0 = 0.0;
    memset(st, 0, sizeof *st);
    hs->cap = 256;
    hs->H = calloc(NCOL * hs->cap, sizeof(double));
    bp->cap = 16;
    bp->B = calloc(bp->cap, sizeof(double));
    if (!hs->H || !bp->B) { fprintf(stderr, "out of memory\n"); exit(2); }
    double a0[NCOL] = {-span, -p->omega0 * span + phi0, u0, 0.0, phi0, 0.0};
    double a1[NCOL] = {0.0, phi0, u0, 0.0, phi0, 0.0};
    memcpy(hs->H, a0, sizeof a0);
    memcpy(hs->H + NCOL, a1, sizeof a1);
    hs->head = 0;
    hs->count = 2;
    if (a1[C_DU] != du0 || a1[C_DPHI] != dphi0) {
        double a2[NCOL] = {0.0, phi0, u0, du0, phi0, dphi0};
        memcpy(hs->H + 2 * NCOL, a2, sizeof a2);
        hs->count = 3;
    }
    hs->cursor = hs->count - 2;
    /* the initial mode (model._initial_mode); the default state slips down */
    int ok;
    double nD = delayed(hs, p, u0, phi0, phi0, &ok);
    if (!ok) { fprintf(stderr, "internal error: initial history\n"); exit(2); }
    int mode;
    if (du0 > -p->v0)
        mode = SLIP_DOWN;
    else if (du0 < -p->v0)
        mode = SLIP_UP;
    else
        mode = axial_mode_at_rest(nD, p->lam);
    st->mode = mode;
    st->texit = INFINITY;
    st->nD_frozen = nD;
    st->t_bounce = NAN;
    st->y[0] = u0;
    st->y[1] = du0;
    st->y[2] = phi0;
    st->y[3] = dphi0;
    st->y[4] = 0.0;
    st->y[5] = 0.0;
    bp->head = 0;
    bp->count = 0;
    bp_push(bp, phi0);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc < 9) {
        fprintf(stderr, "usage: %s n psi beta lam W0 omega0 dt t_end [dphi0 [repeats]]\n",
                argv[0]);
        return 1;
    }
    Par p;
    p.n = (double)atoi(argv[1]);
    p.psi = atof(argv[2]);
    p.beta = atof(argv[3]);
    p.lam = atof(argv[4]);
    p.W0 = atof(argv[5]);
    p.omega0 = atof(argv[6]);
    double dt = atof(argv[7]);
    double t_end = atof(argv[8]);
    double dphi0 = argc > 9 ? atof(argv[9]) : 1e-3 * p.omega0;
    int repeats = argc > 10 ? atoi(argv[10]) : 1;
    if (repeats < 1)
        repeats = 1;
    if (!(p.W0 > p.lam) || !(p.n >= 1) || !(p.omega0 > 0) || !(dt > 0) || !(t_end > 0)) {
        fprintf(stderr, "invalid arguments (need W0 > lam, n >= 1, omega0, dt, t_end > 0)\n");
        return 1;
    }
    const double two_pi = 2.0 * PI;
    p.v0 = p.omega0 * (p.W0 - p.lam) / two_pi;
    p.kappa = p.v0 / p.omega0;
    p.dtheta = 2.0 * PI / p.n;
    p.d0 = p.W0 - p.lam;

    State st;
    double best = INFINITY;
    for (int r = 0; r < repeats; r++) {
        newton_calls = 0;
        newton_iters = 0;
        Hist hs;
        Bps bp;
        setup(&p, dphi0, &st, &hs, &bp);
        double t0 = now();
        run(&p, &st, &hs, &bp, dt, t_end, INFINITY);
        double el = now() - t0;
        if (el < best)
            best = el;
        free(hs.H);
        free(bp.B);
    }
    double T = st.t;   /* t_start = 0 */
    printf("{\"std_dphi\": %.17g, \"mean_g\": %.17g, \"t_final\": %.17g, \"status\": \"%s\", "
           "\"steps\": %ld, \"grid_steps\": %ld, \"events\": %ld, \"rhs\": %ld, "
           "\"switches\": %ld, \"breakpoints\": %ld, \"locate_iters\": %ld, "
           "\"newton_calls\": %ld, \"newton_iters\": %ld, "
           "\"axial_stick_time\": %.17g, \"torsional_stick_time\": %.17g, "
           "\"y\": [%.17g, %.17g, %.17g, %.17g], \"events_by_kind\": {",
           T > 0 ? st.y[4] / T : NAN, T > 0 ? st.y[5] / T : NAN, st.t,
           STATUS_NAMES[st.status], st.steps, st.k, st.nev, st.rhs, st.switches,
           st.breakpoints, st.locate_iters, newton_calls, newton_iters, st.t_axial, st.t_torsional,
           st.y[0], st.y[1], st.y[2], st.y[3]);
    int first = 1;
    for (int kk = 1; kk < NEV_KINDS; kk++) {
        if (kk == EV_BREAKPOINT || kk == EV_ANGLE_STOP)
            continue;
        printf("%s\"%s\": %ld", first ? "" : ", ", EVENT_NAMES[kk], st.ev_kind[kk]);
        first = 0;
    }
    printf("}, \"repeats\": %d, \"seconds\": %.9g}\n", repeats, best);
    return st.status == FINISHED || st.status == BOUNCED ? 0 : 3;
}
