build-f16/host/tool/obj/kernel/rmk_flip.o: kernel/rmk_flip.c \
 kernel/rmk_ops.h kernel/rmk_mesh2.h kernel/rmk_config.h \
 kernel/rmk_status.h arena/rmk_arena.h kernel/rmk_math.h kernel/rmk_sdf.h \
 kernel/rmk_slots.h kernel/rmk_predicates.h
kernel/rmk_ops.h:
kernel/rmk_mesh2.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_math.h:
kernel/rmk_sdf.h:
kernel/rmk_slots.h:
kernel/rmk_predicates.h:
