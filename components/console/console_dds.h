/**
 * @file console_dds.h
 * @brief dock-console's DDS side: a participant with the node framework's configuration rule
 *        (--dds-config, else CYCLONEDDS_URI, else the built-in loopback-only one) and a KEEP_ALL
 *        reader of every topic of the QoS table, as dock-recorder has. No writer at all, not even
 *        the ComponentHealth one every component has (dock_node_init creates it): with security the
 *        console's grant (deploy/security/grants.txt) allows no publication.
 */
#ifndef CONSOLE_DDS_H
#define CONSOLE_DDS_H

#include "console_derived.h"
#include "console_store.h"
#include "dock_node.h"

typedef struct console_dds {
  dock_node n; /**< the framework's node (its participant, waitset, readers, log) */
  dds_entity_t rd[DOCK_T_COUNT];
  console_store *store;
  console_deriver der;
} console_dds;

/** Join domain opt->domain and read every topic. @return DOCK_OK or DOCK_ERR_IO (logged). */
int console_dds_init(console_dds *c, const dock_node_opts *opt, console_store *store);
/** Take what has arrived (waits at most @p timeout for it) into the store. */
void console_dds_poll(console_dds *c, dds_duration_t timeout);
void console_dds_fini(console_dds *c);

#endif
