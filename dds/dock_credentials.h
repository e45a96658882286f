/**
 * @file dock_credentials.h
 * @brief When this node's DDS Security credentials run out (issue 16, item 7). DDS Security
 *        deletes a participant whose identity certificate or grant expires, and says nothing:
 *        every node reads both validity ends from its Cyclone config at start, warns ahead, and
 *        names the expiry when its run fails after it.
 */
#ifndef DOCK_CREDENTIALS_H
#define DOCK_CREDENTIALS_H

#include <stddef.h>
#include <time.h>

/** [s] a validity end closer than this at start is warned about */
#define DOCK_CREDENTIALS_WARN_S (24 * 3600)

typedef struct dock_credentials {
  int secure;                /**< [-] 1: the config has a <Security> section (the node runs DDS Security) */
  time_t identity_not_after; /**< [s since the epoch] the identity certificate's notAfter (0: none found) */
  time_t grant_not_after;    /**< [s since the epoch] the permissions grant's <not_after> (0: none found) */
} dock_credentials;

/**
 * Read the validity ends named by the Cyclone configuration @p config (the value of
 * CYCLONEDDS_URI: file://PATH or inline XML). Without a <Security> section both stay 0.
 * @return 0, or -1 with one line in @p why (an unreadable certificate or grant).
 */
int dock_credentials_read(const char *config, dock_credentials *c, char *why, size_t why_len);

/** The earlier of the two ends (0: none). */
time_t dock_credentials_end(const dock_credentials *c);

#endif
