build-f16/host/tool/obj/kernel/rmk_status.o: kernel/rmk_status.c \
 kernel/rmk_status.h
kernel/rmk_status.h:
