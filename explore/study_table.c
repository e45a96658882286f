/* The table of studies: adding a study is its own file and one row here. */
#include <string.h>

#include "study.h"

extern const dock_study study_fig6, study_fig4, study_map, study_montecarlo, study_sensitivity, study_delay, study_prob_u,
    study_compare, study_prob_map, study_robust_kf;

const dock_study *const dock_studies[] = {&study_fig6,        &study_fig4,      &study_map,    &study_montecarlo,
                                          &study_sensitivity, &study_delay,     &study_prob_u, &study_compare,
                                          &study_prob_map,    &study_robust_kf, NULL};

const dock_study *dock_study_find(const char *name)
{
  for (int i = 0; dock_studies[i] != NULL; i++)
    if (strcmp(dock_studies[i]->name, name) == 0) return dock_studies[i];
  return NULL;
}
