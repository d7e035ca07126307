build-f16/host/tool/obj/kernel/rmk_elem.o: kernel/rmk_elem.c \
 kernel/rmk_elem.h kernel/rmk_config.h
kernel/rmk_elem.h:
kernel/rmk_config.h:
