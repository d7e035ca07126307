build-f16/host/tool/obj/kernel/rmk_bgrid.o: kernel/rmk_bgrid.c \
 kernel/rmk_bgrid.h kernel/rmk_config.h arena/rmk_arena.h \
 kernel/rmk_mesh2.h kernel/rmk_status.h kernel/rmk_math.h \
 kernel/rmk_ops.h kernel/rmk_sdf.h kernel/rmk_predicates.h
kernel/rmk_bgrid.h:
kernel/rmk_config.h:
arena/rmk_arena.h:
kernel/rmk_mesh2.h:
kernel/rmk_status.h:
kernel/rmk_math.h:
kernel/rmk_ops.h:
kernel/rmk_sdf.h:
kernel/rmk_predicates.h:
