// Square [0,1]^2 with a hole of radius 0.2, triangles and quads, extruded one layer (0.1):
// prisms and hexahedra (vtank test mesh).
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Disk(2) = {0.5, 0.5, 0, 0.2};
BooleanDifference(3) = {Surface{1}; Delete;}{Surface{2}; Delete;};
Mesh.CharacteristicLengthMax = 0.12;
Recombine Surface{3};
Mesh.RecombinationAlgorithm = 0;
out[] = Extrude {0, 0, 0.1} { Surface{3}; Layers{1}; Recombine; };
Physical Surface("frontAndBack") = {3, out[0]};
Physical Surface("cylinderWall") = {out[6]};
Physical Surface("outer") = {out[2], out[3], out[4], out[5]};
Physical Volume("fluid") = {out[1]};
