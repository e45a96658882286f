#include "dock_status.h"

#include <stdarg.h>
#include <stdio.h>

int dock_fail(dock_error *err, int status, const char *fmt, ...)
{
  if (err != NULL) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
  }
  return status;
}

const char *dock_status_name(int status)
{
  switch (status) {
    case DOCK_OK: return "ok";
    case DOCK_ERR_BAD_PARAM: return "bad parameter";
    case DOCK_ERR_IO: return "i/o error";
    case DOCK_ERR_NUMERIC: return "numerical failure";
    case DOCK_ERR_STATE: return "wrong state";
    case DOCK_ERR_BAD_INPUT: return "bad input sample";
    case DOCK_STOPPED: return "stopped";
    default: return "unknown status";
  }
}
