build-f16/host/tool/obj/port/host/rmk_port_host.o: \
 port/host/rmk_port_host.c port/rmk_port.h
port/rmk_port.h:
