build-f16/host/tool/obj/tools/meshio_fmt.o: tools/meshio_fmt.c \
 tools/meshio_fmt.h
tools/meshio_fmt.h:
