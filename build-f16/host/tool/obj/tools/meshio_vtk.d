build-f16/host/tool/obj/tools/meshio_vtk.o: tools/meshio_vtk.c \
 tools/meshio.h tools/meshio_fmt.h
tools/meshio.h:
tools/meshio_fmt.h:
