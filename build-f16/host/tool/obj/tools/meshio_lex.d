build-f16/host/tool/obj/tools/meshio_lex.o: tools/meshio_lex.c \
 tools/meshio.h
tools/meshio.h:
