// Unit box of tetrahedra with named boundary groups (vtank test mesh).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.CharacteristicLengthMax = 0.35;
Physical Surface("inlet") = {1};
Physical Surface("outlet") = {2};
Physical Surface("sideWalls") = {3, 4, 5, 6};
Physical Volume("fluid") = {1};
