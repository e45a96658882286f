/**
 * @file dock_sd.h
 * @brief The service manager's notifications (sd_notify(3)) of a node run as a systemd
 *        `Type=notify` unit with `WatchdogSec=`; the executor calls them, no node does.
 *
 * Without NOTIFY_SOCKET (not under systemd, or not Type=notify) every call does nothing: sd_notify
 * checks it itself. The watchdog interval is the unit's (WATCHDOG_USEC, sd_watchdog_enabled(3)).
 */
#ifndef DOCK_SD_H
#define DOCK_SD_H

#include <stdint.h>

/** READY=1 with STATUS=@p status: the node is up, its participant on the domain, and waits for
 *  its run (call once). A unit is "started" then, not when its peers on other hosts are up: a
 *  target's start never waits for another host (docs/decisions.md). */
void dock_sd_ready(const char *status);

/** STATUS=@p status: what the node does now (RUNNING, with its detail). */
void dock_sd_status(const char *status);

/** WATCHDOG=1 if the unit has a watchdog and a quarter of its interval passed since the last one;
 *  called wherever liveliness is asserted: every round of the loop and every pause of the start-up
 *  wait (from READY on, as systemd arms it). @p now_ns: CLOCK_MONOTONIC. */
void dock_sd_watchdog(int64_t now_ns);

/** STOPPING=1 with STATUS=@p status: the run is over, the node is finishing. */
void dock_sd_stopping(const char *status);

#endif
