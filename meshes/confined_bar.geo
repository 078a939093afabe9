// confined_bar.geo -- the plate-impact layers as a square prism: copper flyer, marble in two
// layers (gauge plane 1 between them, gauge plane 2 at the marble-PMMA interface), PMMA backing.
// With rollers on the physical surface "lateral" (zero normal displacement on every lateral face
// of every body) the bar is in uniaxial strain: the exact 1D layered solution holds at all times.
// Units: millimetres. Impact along +z: specimen front at z = 0, flyer at
// z in [-gap - flyer_thickness, -gap]. The cross-section is centred on the z axis.
//
// The three specimen layers are one conforming stack (shared nodes at the interfaces); the flyer
// is a separate body with no shared nodes. Every constant can be overridden from a case file.
//
// kind = 0: unstructured isotropic Delaunay tetrahedra (for the lattice).
// kind = 1: hexahedra (for the continuum): a structured (transfinite, recombined) square extruded
//           layer by layer with Layers{} and Recombine.

DefineConstant[
  flyer_thickness = {5, Name "Parameters/flyer_thickness"},
  marble1_thickness = {2, Name "Parameters/marble1_thickness"},
  marble2_thickness = {6, Name "Parameters/marble2_thickness"},
  pmma_thickness = {12, Name "Parameters/pmma_thickness"},
  width = {6, Name "Parameters/width"},
  gap = {0.5, Name "Parameters/gap"},
  h = {1, Name "Parameters/h"},
  kind = {0, Choices{0 = "tetrahedral", 1 = "hexahedral"}, Name "Parameters/kind"}
];
// The flyer defaults to the specimen's width (a second block so the default can use it).
DefineConstant[ flyer_width = {width, Name "Parameters/flyer_width"} ];

// Every meshing option is set here, so the mesh depends neither on gmsh's defaults nor on a
// user's gmshrc.
Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFactor = 1;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeFromPoints = 1;
Mesh.MeshSizeExtendFromBoundary = 1;
Mesh.Algorithm = 6;   // Frontal-Delaunay for the cross-sections (tetrahedral kind)
Mesh.Algorithm3D = 1; // Delaunay for the tetrahedra
Mesh.ElementOrder = 1;
Mesh.RecombineAll = (kind == 1);
Mesh.RecombinationAlgorithm = 1; // blossom
Mesh.SubdivisionAlgorithm = 0;

// Square of side square_side in the plane z = square_z; returns its surface tag in square_surface.
Macro MakeSquare
  a = square_side / 2;
  p0 = newp;
  Point(p0) = {-a, -a, square_z, h};
  Point(p0 + 1) = {a, -a, square_z, h};
  Point(p0 + 2) = {a, a, square_z, h};
  Point(p0 + 3) = {-a, a, square_z, h};
  l0 = newl;
  Line(l0) = {p0, p0 + 1};
  Line(l0 + 1) = {p0 + 1, p0 + 2};
  Line(l0 + 2) = {p0 + 2, p0 + 3};
  Line(l0 + 3) = {p0 + 3, p0};
  loop = newll;
  Curve Loop(loop) = {l0, l0 + 1, l0 + 2, l0 + 3};
  square_surface = news;
  Plane Surface(square_surface) = {loop};
  If (kind == 1)
    Transfinite Curve{l0, l0 + 1, l0 + 2, l0 + 3} = Max(1, Round(square_side / h)) + 1;
    Transfinite Surface{square_surface};
    Recombine Surface{square_surface};
  EndIf
Return

// Extrudes surface layer_base by layer_thickness along +z; returns the extrusion list in layer[]
// (layer[0] = top surface, layer[1] = volume, layer[2..5] = the four lateral surfaces).
Macro ExtrudeLayer
  If (kind == 1)
    layer[] = Extrude {0, 0, layer_thickness} {
      Surface{layer_base}; Layers{Max(1, Round(layer_thickness / h))}; Recombine;
    };
  Else
    layer[] = Extrude {0, 0, layer_thickness} { Surface{layer_base}; };
  EndIf
Return

// Specimen stack: marble1 from z = 0, then marble2, then PMMA, each extruded from the top of the
// previous one so that the interfaces are shared surfaces (conforming meshes).
square_z = 0; square_side = width;
Call MakeSquare;
front = square_surface;
layer_base = front; layer_thickness = marble1_thickness;
Call ExtrudeLayer;
marble1_top = layer[0]; marble1 = layer[1]; lateral[] = layer[{2 : 5}];
layer_base = marble1_top; layer_thickness = marble2_thickness;
Call ExtrudeLayer;
marble2_top = layer[0]; marble2 = layer[1]; lateral[] += layer[{2 : 5}];
layer_base = marble2_top; layer_thickness = pmma_thickness;
Call ExtrudeLayer;
pmma = layer[1]; lateral[] += layer[{2 : 5}];

// Flyer: its own square, a gap upstream of the specimen front.
square_z = -gap - flyer_thickness; square_side = flyer_width;
Call MakeSquare;
layer_base = square_surface; layer_thickness = flyer_thickness;
Call ExtrudeLayer;
flyer_front = layer[0]; flyer = layer[1]; lateral[] += layer[{2 : 5}];

Physical Volume("flyer") = {flyer};
Physical Volume("marble1") = {marble1};
Physical Volume("marble2") = {marble2};
Physical Volume("pmma") = {pmma};
Physical Surface("gauge_plane_1") = {marble1_top};
Physical Surface("gauge_plane_2") = {marble2_top};
Physical Surface("impact_face") = {flyer_front};
Physical Surface("specimen_front") = {front};
Physical Surface("lateral") = {lateral[]};
