/**
 * @file dock_credentials.h
 * @brief When this node's DDS Security credentials are valid (issue 16, item 7; issue 11, item 5).
 *        DDS Security deletes a participant whose identity certificate or grant expires, and says
 *        nothing: every node reads both validity ends from its Cyclone config at start, warns
 *        ahead, and names the expiry when its run fails after it. A certificate or grant whose
 *        validity has not begun yet (a host clock behind the issuing machine's) is named at start,
 *        before Cyclone refuses it with a line that names neither the file nor the clock.
 */
#ifndef DOCK_CREDENTIALS_H
#define DOCK_CREDENTIALS_H

#include <stddef.h>
#include <time.h>

/** [s] a validity end closer than this at start is warned about */
#define DOCK_CREDENTIALS_WARN_S (24 * 3600)

/** The variable a keystore's configs name their own folder by (dock-keystore writes
 *  file:${DOCK_ROLE_DIR}/identity.pem): Cyclone resolves a relative file: against the process's
 *  working directory, never the config's, so a moved keystore needs the node to say where it is. */
#define DOCK_ROLE_DIR_VAR "DOCK_ROLE_DIR"

/** The files whose validity start is checked: identity certificate, identity CA, permissions CA, grant */
#define DOCK_CREDENTIALS_STARTS 4

typedef struct dock_credential_start {
  const char *what;  /**< "identity certificate", "identity CA certificate", ... */
  char path[4096];   /**< the file, as the config names it once ${VAR}s are expanded */
  time_t not_before; /**< [s since the epoch] its notBefore, or the grant's <not_before> */
} dock_credential_start;

typedef struct dock_credentials {
  int secure;                /**< [-] 1: the config has a <Security> section (the node runs DDS Security) */
  time_t identity_not_after; /**< [s since the epoch] the identity certificate's notAfter (0: none found) */
  time_t grant_not_after;    /**< [s since the epoch] the permissions grant's <not_after> (0: none found) */
  int n_start;               /**< [-] entries of start[] read */
  dock_credential_start start[DOCK_CREDENTIALS_STARTS];
} dock_credentials;

/**
 * Read the validity ends named by the Cyclone configuration @p config (the value of
 * CYCLONEDDS_URI: file://PATH or inline XML). Without a <Security> section both stay 0.
 * ${NAME} in a file name is the environment's NAME, as Cyclone expands it.
 * @return 0, or -1 with one line in @p why (an unreadable certificate or grant).
 */
int dock_credentials_read(const char *config, dock_credentials *c, char *why, size_t why_len);

/** The earlier of the two ends (0: none). */
time_t dock_credentials_end(const dock_credentials *c);

/**
 * Has every certificate and the grant begun its validity at @p now?
 * @return 0, or -1 with one line in @p why naming the first that has not: its file, its start,
 *         the host clock, and that the clocks must agree.
 */
int dock_credentials_started(const dock_credentials *c, time_t now, char *why, size_t why_len);

/**
 * The folder of the last config file in @p config (a CYCLONEDDS_URI) that names ${DOCK_ROLE_DIR}:
 * a keystore role's config names its files relative to its own folder.
 * @return 1 with the folder in @p dir, 0 if no file names it, -1 if the folder does not fit.
 */
int dock_credentials_role_dir(const char *config, char *dir, size_t len);

#endif
