build-f16/host/tool/obj/tools/meshio_msh.o: tools/meshio_msh.c \
 tools/meshio.h tools/meshio_fmt.h
tools/meshio.h:
tools/meshio_fmt.h:
