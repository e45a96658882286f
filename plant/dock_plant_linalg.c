#include "dock_plant_linalg.h"

#include <math.h>
#include <string.h>

enum { N = DOCK_PLANT_NZ };

/* Terms beyond this are below the last bit of the sum for arguments of norm <= 1/2. */
#define TAYLOR_MAX_TERMS 40
#define TAYLOR_PIECE_NORM 0.5

double dock_plant_norm_inf(const double A[N][N])
{
  double best = 0.0;
  for (int i = 0; i < N; i++) {
    double s = 0.0;
    for (int j = 0; j < N; j++) s += fabs(A[i][j]);
    if (s > best) best = s;
  }
  return best;
}

static void matmul(const double A[N][N], const double B[N][N], double C[N][N])
{
  double T[N][N];
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      double s = 0.0;
      for (int k = 0; k < N; k++) s += A[i][k] * B[k][j];
      T[i][j] = s;
    }
  memcpy(C, T, sizeof T);
}

void dock_plant_expm(const double Mbal[N][N], const double scale[N], double tau, double out[N][N])
{
  double A[N][N];
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) A[i][j] = Mbal[i][j] * tau;
  /* Scaling and squaring: exp(A) = exp(A / 2^s)^(2^s). */
  int s = 0;
  double nrm = dock_plant_norm_inf(A);
  while (nrm > TAYLOR_PIECE_NORM) {
    nrm *= 0.5;
    s++;
  }
  double f = ldexp(1.0, -s);
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) A[i][j] *= f;
  double E[N][N], term[N][N];
  memset(E, 0, sizeof E);
  for (int i = 0; i < N; i++) E[i][i] = 1.0;
  memcpy(term, E, sizeof term);
  for (int k = 1; k <= TAYLOR_MAX_TERMS; k++) {
    matmul(term, A, term);
    double tn = 0.0;
    for (int i = 0; i < N; i++)
      for (int j = 0; j < N; j++) {
        term[i][j] /= (double)k;
        E[i][j] += term[i][j];
        tn = fmax(tn, fabs(term[i][j]));
      }
    if (tn < 1e-18) break;
  }
  for (int q = 0; q < s; q++) matmul(E, E, E);
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) out[i][j] = E[i][j] * scale[i] / scale[j];
}

void dock_plant_expm_action(const double Mbal[N][N], const double scale[N], double tau, const double z0[N], double z[N])
{
  double w[N];
  for (int i = 0; i < N; i++) w[i] = z0[i] / scale[i];
  double nrm = dock_plant_norm_inf(Mbal) * tau;
  int pieces = 1;
  while (nrm / pieces > TAYLOR_PIECE_NORM) pieces *= 2;
  double h = tau / pieces;
  for (int p = 0; p < pieces; p++) {
    double sum[N], term[N], next[N];
    memcpy(sum, w, sizeof sum);
    memcpy(term, w, sizeof term);
    double sn = 0.0;
    for (int i = 0; i < N; i++) sn = fmax(sn, fabs(sum[i]));
    for (int k = 1; k <= TAYLOR_MAX_TERMS; k++) {
      double tn = 0.0;
      for (int i = 0; i < N; i++) {
        double s = 0.0;
        for (int j = 0; j < N; j++) s += Mbal[i][j] * term[j];
        next[i] = s * h / (double)k;
        tn = fmax(tn, fabs(next[i]));
      }
      for (int i = 0; i < N; i++) {
        term[i] = next[i];
        sum[i] += next[i];
      }
      if (tn <= 1e-18 * sn) break;
    }
    memcpy(w, sum, sizeof w);
  }
  for (int i = 0; i < N; i++) z[i] = w[i] * scale[i];
}
