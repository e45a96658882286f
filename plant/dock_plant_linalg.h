/* Private to the plant: the matrix exponential of the balanced augmented system.
 *
 * A phase's derivative matrix M (z' = M z) is balanced by a diagonal scale D
 * (velocities by the fastest rate omega, forces by m omega^2) so that the entries of
 * D^-1 M D are all of the order of omega; the Taylor series of exp(D^-1 M D tau) then
 * converges in a handful of terms without cancellation even for stiff impulsive contacts. */
#ifndef DOCK_PLANT_LINALG_H
#define DOCK_PLANT_LINALG_H

#include "dock_plant.h"

/** out = exp(Mbal * tau) in the original coordinates: D exp(Mbal tau) D^-1. */
void dock_plant_expm(const double Mbal[DOCK_PLANT_NZ][DOCK_PLANT_NZ], const double scale[DOCK_PLANT_NZ], double tau,
                     double out[DOCK_PLANT_NZ][DOCK_PLANT_NZ]);

/** z = exp(M tau) z0 without forming the matrix (Taylor series of the balanced system). */
void dock_plant_expm_action(const double Mbal[DOCK_PLANT_NZ][DOCK_PLANT_NZ], const double scale[DOCK_PLANT_NZ], double tau,
                            const double z0[DOCK_PLANT_NZ], double z[DOCK_PLANT_NZ]);

/** Infinity norm of a matrix. */
double dock_plant_norm_inf(const double A[DOCK_PLANT_NZ][DOCK_PLANT_NZ]);

#endif
