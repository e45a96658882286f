/**
 * @file dock_scenario_text.h
 * @brief The canonical scenario text that travels in ScenarioParams.
 *
 * The sender writes its finalized dock_params as INI text, every value bit-exact (%.17g);
 * a receiver reads it with the project's one parser (dock_params_load_file) and
 * finalizes it, which gives back the same doubles. Parameters that finalize derives when
 * they are not given (m_f, b_f, t_imp or K_i, U) are left out unless given, so the
 * receiver derives them with the same code; so is a default that is not finite (F_c_max).
 */
#ifndef DOCK_SCENARIO_TEXT_H
#define DOCK_SCENARIO_TEXT_H

#include <stddef.h>
#include <stdint.h>

#include "dock_params.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Write @p p (finalized) as INI text into @p buf. @return DOCK_OK or DOCK_ERR_BAD_PARAM (too long). */
int dock_scenario_to_text(const dock_params *p, char *buf, size_t len, dock_error *err);

/**
 * Parse @p text (named @p what in errors) with dock_params_load_file and finalize it.
 * @return DOCK_OK or the parser's status.
 */
int dock_scenario_from_text(const char *text, const char *what, dock_params *p, dock_error *err);

/** True if every parameter of @p a and @p b has the same bits. */
int dock_scenario_same_values(const dock_params *a, const dock_params *b);

/** FNV-1a 64 of @p text. */
uint64_t dock_scenario_hash(const char *text);

#ifdef __cplusplus
}
#endif
#endif
