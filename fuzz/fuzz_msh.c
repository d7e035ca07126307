/*
 * fuzz_msh.c - libFuzzer target: the Gmsh MSH 2.2 / 4.1 reader
 * (tools/meshio_msh.c through meshio_read on a .msh path), then on a
 * successful read compaction, the tool's kernel import, rmk_mesh2_check,
 * gradient limiting of the first scalar node field and an MSH 2.2 write /
 * read-back round trip. The properties are listed in fuzz_meshfile.h.
 */
#include "fuzz_meshfile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[320];
    meshio_mesh m;
    meshio_error err;
    int rc;
    fuzz_tmp_path(path, sizeof path, "in.msh");
    fuzz_write_file(path, data, size);
    err.msg[0] = '\0';
    rc = meshio_read(path, &m, &err);
    fuzz_meshfile_after_read(path, &m, rc, &err, "rt.msh", meshio_write_msh, meshio_read_msh);
    meshio_free(&m);
    return 0;
}
