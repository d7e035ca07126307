/*
 * rmk.h - everything a firmware needs from rmk, in one include.
 * Build: compile every .c file of kernel/ and arena/ with -Ikernel -Iarena -Iport
 * (and -Iconfig or your own RMK_CONFIG_HEADER); provide the two hooks of
 * port/rmk_port.h or link one of port/<platform>/.
 */
#ifndef RMK_H
#define RMK_H

#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_math.h"
#include "rmk_mesh2.h"
#include "rmk_predicates.h"
#include "rmk_sdf.h"
#include "rmk_size_geom.h"
#include "rmk_gradlimit.h"
#include "rmk_elem.h"
#include "rmk_size_error.h"
#include "rmk_ops.h"
#include "rmk_geom.h"
#include "rmk_bsdf.h"
#include "rmk_project.h"
#include "rmk_density.h"
#include "rmk_smooth.h"
#include "rmk_remesh.h"
#include "rmk_bgrid.h"
#include "rmk_move.h"
#include "rmk_bgmesh.h"
#include "rmk_generate.h"

#define RMK_VERSION_MAJOR 0
#define RMK_VERSION_MINOR 1
#define RMK_VERSION_PATCH 0

#endif /* RMK_H */
