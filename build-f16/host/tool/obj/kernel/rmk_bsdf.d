build-f16/host/tool/obj/kernel/rmk_bsdf.o: kernel/rmk_bsdf.c \
 kernel/rmk_bsdf.h kernel/rmk_config.h kernel/rmk_status.h \
 arena/rmk_arena.h kernel/rmk_mesh2.h kernel/rmk_math.h kernel/rmk_sdf.h \
 kernel/rmk_geom.h kernel/rmk_predicates.h
kernel/rmk_bsdf.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_mesh2.h:
kernel/rmk_math.h:
kernel/rmk_sdf.h:
kernel/rmk_geom.h:
kernel/rmk_predicates.h:
