build-f16/host/tool/obj/kernel/rmk_geom.o: kernel/rmk_geom.c \
 kernel/rmk_geom.h kernel/rmk_config.h kernel/rmk_status.h \
 kernel/rmk_sdf.h kernel/rmk_math.h kernel/rmk_predicates.h
kernel/rmk_geom.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
kernel/rmk_sdf.h:
kernel/rmk_math.h:
kernel/rmk_predicates.h:
