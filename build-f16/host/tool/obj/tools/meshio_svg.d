build-f16/host/tool/obj/tools/meshio_svg.o: tools/meshio_svg.c \
 tools/cli_svg.h tools/meshio.h
tools/cli_svg.h:
tools/meshio.h:
