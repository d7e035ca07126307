build-f16/host/tool/obj/tools/meshio_cli.o: tools/meshio_cli.c \
 tools/rmk_cli.h tools/cli_size.h tools/meshio.h tools/cli_svg.h \
 kernel/rmk_mesh2.h kernel/rmk_config.h kernel/rmk_status.h \
 arena/rmk_arena.h kernel/rmk_math.h
tools/rmk_cli.h:
tools/cli_size.h:
tools/meshio.h:
tools/cli_svg.h:
kernel/rmk_mesh2.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_math.h:
