build-f16/host/tool/obj/tools/meshio_medit.o: tools/meshio_medit.c \
 tools/meshio.h tools/meshio_fmt.h
tools/meshio.h:
tools/meshio_fmt.h:
