build-f16/host/tool/obj/tools/cli_mesh.o: tools/cli_mesh.c tools/cases.h \
 kernel/rmk.h kernel/rmk_config.h kernel/rmk_status.h arena/rmk_arena.h \
 kernel/rmk_math.h kernel/rmk_mesh2.h kernel/rmk_predicates.h \
 kernel/rmk_sdf.h kernel/rmk_size_geom.h kernel/rmk_gradlimit.h \
 kernel/rmk_elem.h kernel/rmk_size_error.h kernel/rmk_ops.h \
 kernel/rmk_geom.h kernel/rmk_bsdf.h kernel/rmk_project.h \
 kernel/rmk_density.h kernel/rmk_smooth.h kernel/rmk_remesh.h \
 kernel/rmk_bgrid.h kernel/rmk_move.h kernel/rmk_bgmesh.h \
 kernel/rmk_generate.h kernel/rmk_geom.h tools/cli_size.h tools/meshio.h \
 tools/kmesh.h
tools/cases.h:
kernel/rmk.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_math.h:
kernel/rmk_mesh2.h:
kernel/rmk_predicates.h:
kernel/rmk_sdf.h:
kernel/rmk_size_geom.h:
kernel/rmk_gradlimit.h:
kernel/rmk_elem.h:
kernel/rmk_size_error.h:
kernel/rmk_ops.h:
kernel/rmk_geom.h:
kernel/rmk_bsdf.h:
kernel/rmk_project.h:
kernel/rmk_density.h:
kernel/rmk_smooth.h:
kernel/rmk_remesh.h:
kernel/rmk_bgrid.h:
kernel/rmk_move.h:
kernel/rmk_bgmesh.h:
kernel/rmk_generate.h:
kernel/rmk_geom.h:
tools/cli_size.h:
tools/meshio.h:
tools/kmesh.h:
