build-f16/host/tool/obj/kernel/rmk_sqrt.o: kernel/rmk_sqrt.c \
 kernel/rmk_math.h kernel/rmk_config.h
kernel/rmk_math.h:
kernel/rmk_config.h:
