build-f16/host/tool/obj/kernel/rmk_density.o: kernel/rmk_density.c \
 kernel/rmk_density.h kernel/rmk_config.h kernel/rmk_status.h \
 arena/rmk_arena.h kernel/rmk_mesh2.h kernel/rmk_math.h kernel/rmk_sdf.h \
 kernel/rmk_ops.h
kernel/rmk_density.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_mesh2.h:
kernel/rmk_math.h:
kernel/rmk_sdf.h:
kernel/rmk_ops.h:
