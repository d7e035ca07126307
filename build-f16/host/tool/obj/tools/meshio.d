build-f16/host/tool/obj/tools/meshio.o: tools/meshio.c tools/meshio.h
tools/meshio.h:
