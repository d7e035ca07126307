build-f16/host/tool/obj/tools/cli_svg.o: tools/cli_svg.c tools/cli_svg.h \
 tools/meshio.h
tools/cli_svg.h:
tools/meshio.h:
