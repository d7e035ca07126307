build-f16/host/tool/obj/kernel/rmk_size_geom.o: kernel/rmk_size_geom.c \
 kernel/rmk_size_geom.h kernel/rmk_config.h kernel/rmk_status.h \
 arena/rmk_arena.h kernel/rmk_mesh2.h kernel/rmk_math.h kernel/rmk_sdf.h
kernel/rmk_size_geom.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_mesh2.h:
kernel/rmk_math.h:
kernel/rmk_sdf.h:
