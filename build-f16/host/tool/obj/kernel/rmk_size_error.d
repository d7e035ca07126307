build-f16/host/tool/obj/kernel/rmk_size_error.o: kernel/rmk_size_error.c \
 kernel/rmk_size_error.h kernel/rmk_config.h kernel/rmk_status.h \
 kernel/rmk_mesh2.h arena/rmk_arena.h kernel/rmk_math.h kernel/rmk_elem.h
kernel/rmk_size_error.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
kernel/rmk_mesh2.h:
arena/rmk_arena.h:
kernel/rmk_math.h:
kernel/rmk_elem.h:
