MeshVersionFormatted 1
Dimension 3
SolAtVertices
4
1 1
0.5
0.25
0.125
0.0625
End
