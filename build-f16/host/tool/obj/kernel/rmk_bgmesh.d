build-f16/host/tool/obj/kernel/rmk_bgmesh.o: kernel/rmk_bgmesh.c \
 kernel/rmk_bgmesh.h kernel/rmk_config.h kernel/rmk_status.h \
 arena/rmk_arena.h kernel/rmk_mesh2.h kernel/rmk_math.h kernel/rmk_bsdf.h \
 kernel/rmk_sdf.h kernel/rmk_density.h kernel/rmk_ops.h \
 kernel/rmk_predicates.h
kernel/rmk_bgmesh.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_mesh2.h:
kernel/rmk_math.h:
kernel/rmk_bsdf.h:
kernel/rmk_sdf.h:
kernel/rmk_density.h:
kernel/rmk_ops.h:
kernel/rmk_predicates.h:
