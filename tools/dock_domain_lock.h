/**
 * @file dock_domain_lock.h
 * @brief One run per DDS domain on this host: dock-launch claims its domain with an flock'd file
 *        (`$XDG_RUNTIME_DIR/dock-launch/domain-N.lock`, else /tmp), held for the run. Without
 *        --domain it takes the first free domain from 0; with --domain N held by another run it
 *        refuses, naming that run. Two runs on one workstation thus never see each other's samples.
 */
#ifndef DOCK_DOMAIN_LOCK_H
#define DOCK_DOMAIN_LOCK_H

#include <stddef.h>

/** [-] domains tried for a run without --domain: 0 .. DOCK_AUTO_DOMAINS - 1 */
#define DOCK_AUTO_DOMAINS 32

/**
 * Claim @p domain (>= 0), or the first free one if @p domain < 0. The lock file records @p who.
 * @return the file descriptor that holds the claim (keep it open for the run) and sets
 *         @p claimed, or -1 with one line in @p why.
 */
int dock_domain_claim(int domain, const char *who, int *claimed, char *why, size_t why_len);

#endif
