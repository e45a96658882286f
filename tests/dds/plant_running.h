/* What the test peers wait for before they act: dock-plant's ComponentHealth RUNNING. */
#ifndef TEST_PLANT_RUNNING_H
#define TEST_PLANT_RUNNING_H

#include <stdbool.h>

#include "dock_node.h"

/** Take the health samples @p rd holds: true if one says docking @p docking_id's plant RUNNING. */
static inline bool test_plant_running(dds_entity_t rd, uint32_t docking_id)
{
  void *buf[8] = {NULL};
  dds_sample_info_t info[8];
  bool yes = false;
  int got = dds_take(rd, buf, info, 8, 8);
  for (int i = 0; i < got; i++) {
    const Docking_ComponentHealth *h = buf[i];
    if (info[i].valid_data && h->docking_id == docking_id && h->component == Docking_PLANT && h->state == Docking_RUNNING)
      yes = true;
  }
  if (got > 0) dds_return_loan(rd, buf, got);
  return yes;
}

#endif
