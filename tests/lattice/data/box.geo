// A box [0, lx] x [0, ly] x [0, lz] (mm) of one body "block", for the lattice unit tests.
DefineConstant[
  lx = {6, Name "Parameters/lx"},
  ly = {6, Name "Parameters/ly"},
  lz = {6, Name "Parameters/lz"},
  h = {1, Name "Parameters/h"},
  kind = {0, Name "Parameters/kind"}
];
Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFactor = 1;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeFromPoints = 1;
Mesh.MeshSizeExtendFromBoundary = 1;
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.ElementOrder = 1;
Mesh.RecombineAll = 0;
Point(1) = {0, 0, 0, h};
Point(2) = {lx, 0, 0, h};
Point(3) = {lx, ly, 0, h};
Point(4) = {0, ly, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
out[] = Extrude {0, 0, lz} { Surface{1}; };
Physical Volume("block") = {out[1]};
Physical Surface("bottom") = {1};
Physical Surface("top") = {out[0]};
Physical Surface("sides") = {out[{2 : 5}]};
