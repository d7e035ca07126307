build-f16/host/tool/obj/kernel/rmk_project.o: kernel/rmk_project.c \
 kernel/rmk_project.h kernel/rmk_config.h kernel/rmk_status.h \
 arena/rmk_arena.h kernel/rmk_mesh2.h kernel/rmk_math.h kernel/rmk_sdf.h \
 kernel/rmk_predicates.h
kernel/rmk_project.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_mesh2.h:
kernel/rmk_math.h:
kernel/rmk_sdf.h:
kernel/rmk_predicates.h:
