/**
 * @file dock_domain_lock.h
 * @brief One run per DDS domain and docking id on this host: dock-launch claims them with an
 *        flock'd file (`$XDG_RUNTIME_DIR/dock-launch/domain-N-docking-K.lock`, else /tmp), held
 *        for the run. Without --domain it takes the first domain from 0 free for its docking; with
 *        --domain N held by another run of the same docking it refuses, naming that run. Two runs
 *        of one docking thus never share a domain; runs of different dockings may (each docking's
 *        endpoints are in their own partition, dds/dock_qos.h).
 */
#ifndef DOCK_DOMAIN_LOCK_H
#define DOCK_DOMAIN_LOCK_H

#include <stddef.h>

/** [-] domains tried for a run without --domain: 0 .. DOCK_AUTO_DOMAINS - 1 */
#define DOCK_AUTO_DOMAINS 32

/**
 * Claim @p domain (>= 0) for @p docking_id, or the first one free for it if @p domain < 0. The
 * lock file records @p who.
 * @return the file descriptor that holds the claim (keep it open for the run) and sets
 *         @p claimed, or -1 with one line in @p why.
 */
int dock_domain_claim(int domain, unsigned docking_id, const char *who, int *claimed, char *why, size_t why_len);

#endif
