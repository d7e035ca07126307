build-f16/host/tool/obj/kernel/rmk_quality.o: kernel/rmk_quality.c \
 kernel/rmk_mesh2.h kernel/rmk_config.h kernel/rmk_status.h \
 arena/rmk_arena.h kernel/rmk_math.h kernel/rmk_predicates.h
kernel/rmk_mesh2.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_math.h:
kernel/rmk_predicates.h:
