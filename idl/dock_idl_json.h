/**
 * @file dock_idl_json.h
 * @brief Any sample of the IDL tree as JSON, by the generated field table (dock_idl_fields.h):
 *        every member by its IDL name, arrays as arrays, a bounded sequence as an array of its
 *        elements, a string as a string. Integers of 64 bits are printed as integers, exactly (a
 *        JSON number of cJSON is a double: a nanosecond stamp would lose its last digits); a
 *        double is printed with as many digits as give it back bit for bit; NaN and infinities,
 *        which JSON lacks, as null.
 */
#ifndef DOCK_IDL_JSON_H
#define DOCK_IDL_JSON_H

#include <cJSON.h>

#include "dock_idl_fields.h"

/** @p sample (its C struct from idlc) as a JSON object; NULL if out of memory. */
cJSON *dock_idl_to_json(const dock_idl_struct *st, const void *sample);

/** A 64-bit integer as an exact JSON number (a raw item). */
cJSON *dock_json_int64(long long v);

#endif
