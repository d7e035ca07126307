/*
 * fuzz_medit.c - libFuzzer target: the Medit .mesh and .sol readers
 * (tools/meshio_medit.c through meshio_read on a .mesh path, which reads
 * the .sol beside it). The input is the .mesh text, optionally followed by
 * the line "%%SOL%%" and the .sol text (no separator: no .sol file). Then
 * as fuzz_msh: compaction, kernel import, rmk_mesh2_check, gradient
 * limiting of the field "h", and a Medit write / read-back round trip
 * (fuzz_meshfile.h).
 */
#include "fuzz_meshfile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char sep[] = "\n%%SOL%%\n";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[320], sol[320];
    meshio_mesh m;
    meshio_error err;
    size_t mesh_len = size, i, sl = sizeof sep - 1;
    int rc;
    fuzz_tmp_path(path, sizeof path, "in.mesh");
    fuzz_tmp_path(sol, sizeof sol, "in.sol");
    for (i = 0; i + sl <= size; i++)
        if (memcmp(data + i, sep, sl) == 0) { mesh_len = i; break; }
    fuzz_write_file(path, data, mesh_len);
    if (mesh_len < size) fuzz_write_file(sol, data + mesh_len + sl, size - mesh_len - sl);
    else remove(sol);
    err.msg[0] = '\0';
    rc = meshio_read(path, &m, &err);
    fuzz_meshfile_after_read(path, &m, rc, &err, "rt.mesh", meshio_write_medit, meshio_read_medit);
    meshio_free(&m);
    return 0;
}
