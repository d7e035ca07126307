build-f16/host/tool/obj/tools/rmk_main.o: tools/rmk_main.c \
 tools/rmk_cli.h
tools/rmk_cli.h:
