build-f16/host/tool/obj/arena/rmk_arena.o: arena/rmk_arena.c \
 arena/rmk_arena.h kernel/rmk_status.h
arena/rmk_arena.h:
kernel/rmk_status.h:
