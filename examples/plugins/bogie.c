/* A user model for the `hunting` tool: a two-wheelset bogie, as a plugin.
 *
 * Two wheelsets i = 1 (leading, at +a along the track from the bogie
 * centre) and i = 2 (trailing, at -a), each with lateral displacement y_i
 * and yaw psi_i, run at speed v.  Each is held in a bogie frame by primary
 * springs (lateral Ky, yaw Kpsi); the frame is held to the car body, which
 * runs straight, by secondary springs (lateral Ks, yaw Kspsi).  The frame is
 * massless, so its lateral position y_f and yaw psi_f follow the wheelsets
 * statically (force and moment balance on the frame):
 *
 *   Ky (y1 + y2 - 2 y_f) = Ks y_f
 *   Ky a (y1 - y2 - 2 a psi_f) + Kpsi (psi1 + psi2 - 2 psi_f) = Kspsi psi_f
 *
 *   y_f   = Ky (y1 + y2) / (2 Ky + Ks)
 *   psi_f = (Ky a (y1 - y2) + Kpsi (psi1 + psi2)) / (2 Ky a^2 + 2 Kpsi + Kspsi)
 *
 * and with s_1 = +1, s_2 = -1 the frame point over wheelset i is at
 * y_f + s_i a psi_f.  Each wheelset obeys the linear-creep equations of the
 * libhunting wheelset (docs/model.md: Kalker creep forces, gravitational
 * stiffness) with the conicity lam(y) = lam0 + lam2 y^2 and no flange:
 *
 *   m y_i''   = -(2 f22 / v) y_i' + 2 f22 psi_i - (W lam(y_i) / b) y_i
 *               - Ky (y_i - y_f - s_i a psi_f)
 *   J psi_i'' = -(2 f11 b^2 / v) psi_i' - (2 f11 b lam(y_i) / r0) y_i
 *               + W b lam(y_i) psi_i - Kpsi (psi_i - psi_f)
 *
 * State x = (y1, y1', psi1, psi1', y2, y2', psi2, psi2') [m, m/s, rad, rad/s];
 * straight running x = 0 is an equilibrium at every speed.
 *
 * Checks (tests/cli/plugin_check.py): with a = 0 the antisymmetric motions
 * (y2 = -y1, psi2 = -psi1) leave the frame at rest, so they are exactly the
 * single wheelset with K1y = Ky, K1x b1^2 = Kpsi; the symmetric ones are the
 * single wheelset with K1y = Ky Ks / (2 Ky + Ks), K1x b1^2 = Kpsi Kspsi /
 * (2 Kpsi + Kspsi).  Both Hopf speeds must equal the built-in wheelset's.
 *
 * Build (against an installed libhunting):
 *   cc -shared -fPIC -o bogie.so bogie.c $(pkg-config --cflags --libs hunting)
 * Use:
 *   hunting hopf --system ./bogie.so --primary v --pmin 5 --pmax 200
 *   hunting eig --system ./bogie.so --set v=60
 * ARGS: none (every parameter can be --set). */
#include <hunting/hunting.h>

#include <stdio.h>

enum { P_V, P_M, P_J, P_R0, P_B, P_F11, P_F22, P_W, P_LAM0, P_LAM2, P_KY, P_KPSI, P_KS,
       P_KSPSI, P_A, P_COUNT };

static int bogie_rhs(const double *x, const double *p, double *f, void *user)
{
    const double ky = p[P_KY], kpsi = p[P_KPSI], a = p[P_A];
    const double y1 = x[0], psi1 = x[2], y2 = x[4], psi2 = x[6];
    const double yf = ky * (y1 + y2) / (2.0 * ky + p[P_KS]);
    const double psif = (ky * a * (y1 - y2) + kpsi * (psi1 + psi2)) /
                        (2.0 * ky * a * a + 2.0 * kpsi + p[P_KSPSI]);
    int i;

    (void)user;
    if (!(p[P_V] > 0)) {
        return -1; /* the creep damping needs v > 0 */
    }
    for (i = 0; i < 2; i++) {
        const double *w = x + 4 * i;
        double *g = f + 4 * i;
        const double s = i == 0 ? 1.0 : -1.0;
        const double y = w[0], dy = w[1], psi = w[2], dpsi = w[3];
        const double lam = p[P_LAM0] + p[P_LAM2] * y * y;
        g[0] = dy;
        g[1] = (-(2.0 * p[P_F22] / p[P_V]) * dy + 2.0 * p[P_F22] * psi -
                (p[P_W] * lam / p[P_B]) * y - ky * (y - yf - s * a * psif)) / p[P_M];
        g[2] = dpsi;
        g[3] = (-(2.0 * p[P_F11] * p[P_B] * p[P_B] / p[P_V]) * dpsi -
                (2.0 * p[P_F11] * p[P_B] * lam / p[P_R0]) * y + p[P_W] * p[P_B] * lam * psi -
                kpsi * (psi - psif)) / p[P_J];
    }
    return 0;
}

int hunting_user_system(hunting_system **out, const char *args);

int hunting_user_system(hunting_system **out, const char *args)
{
    static const char *const names[P_COUNT] = {"v", "m", "J", "r0", "b", "f11", "f22", "W",
                                               "lam0", "lam2", "Ky", "Kpsi", "Ks", "Kspsi",
                                               "a"};
    /* [m/s, kg, kg m^2, m, m, N, N, N, 1, 1/m^2, N/m, N m/rad, N/m, N m/rad, m]: the
     * wheelset of docs/model.md (Table 1), conicity 0.2, a 2.5 m wheelbase */
    static const double values[P_COUNT] = {30.0, 1780.0, 967.0, 0.43, 0.7465, 1.5e6, 1.5e6,
                                           70000.0, 0.2, 0.0, 2e6, 2e6, 1e6, 2e6, 1.25};

    if (args != NULL && args[0] != '\0') {
        fprintf(stderr, "bogie: takes no arguments (use --set NAME=VALUE)\n");
        return HUNTING_EINVAL;
    }
    return hunting_system_create(out, 8, P_COUNT, names, values, bogie_rhs, NULL);
}
