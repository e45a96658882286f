/* The field table's lookup by type name (dock_idl_fields.h). */
#include <string.h>

#include "dock_idl_fields.h"

const dock_idl_struct *dock_idl_struct_of(const char *type_name)
{
  for (int i = 0; dock_idl_structs[i] != NULL; i++)
    if (strcmp(dock_idl_structs[i]->type_name, type_name) == 0) return dock_idl_structs[i];
  return NULL;
}
