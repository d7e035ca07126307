build-f16/host/tool/obj/kernel/rmk_predicates.o: kernel/rmk_predicates.c \
 kernel/rmk_predicates.h kernel/rmk_config.h kernel/rmk_math.h
kernel/rmk_predicates.h:
kernel/rmk_config.h:
kernel/rmk_math.h:
