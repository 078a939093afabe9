// plate_impact.geo -- the light-gas-gun plate-impact scene (Zhao et al.): a cylindrical copper
// flyer, a marble specimen in two layers (gauge plane 1 between them, gauge plane 2 at the
// marble-PMMA interface) and a PMMA backing. Units: millimetres. Impact along +z: the specimen
// front lies at z = 0, the flyer at z in [-gap - flyer_thickness, -gap] (a free gap, as in the
// paper where the flyer touches the specimen at 3.00 us).
//
// The three specimen layers are one conforming stack (shared nodes at the interfaces); the flyer
// is a separate body with no shared nodes. Every constant can be overridden from a case file
// (the workbench sets them through ONELAB before the file is parsed).
//
// kind = 0: unstructured isotropic Delaunay tetrahedra (for the lattice: nodes -> particles).
// kind = 1: hexahedra (for the continuum): a recombined disk (Mesh.Algorithm 6 + RecombineAll)
//           extruded layer by layer with Layers{} and Recombine. Mesh.Algorithm 8 stops silently
//           on this disk with gmsh 4.8.4.
//
// Default sizes are representative (the seed paper does not give them): flyer 5 mm, marble
// 2 mm + 6 mm, PMMA 12 mm; the diameter of 74 mm gives about 1e5 nodes (99 424 with gmsh 4.8.4)
// for the 1 mm tetrahedral lattice, flyer included.

DefineConstant[
  flyer_thickness = {5, Name "Parameters/flyer_thickness"},
  marble1_thickness = {2, Name "Parameters/marble1_thickness"},
  marble2_thickness = {6, Name "Parameters/marble2_thickness"},
  pmma_thickness = {12, Name "Parameters/pmma_thickness"},
  diameter = {74, Name "Parameters/diameter"},
  gap = {0.5, Name "Parameters/gap"},
  h = {1, Name "Parameters/h"},
  kind = {0, Choices{0 = "tetrahedral", 1 = "hexahedral"}, Name "Parameters/kind"}
];
// The flyer defaults to the specimen's diameter (a second block so the default can use it).
DefineConstant[ flyer_diameter = {diameter, Name "Parameters/flyer_diameter"} ];

// Every meshing option is set here, so the mesh depends neither on gmsh's defaults nor on a
// user's gmshrc.
Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFactor = 1;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeFromPoints = 1;
Mesh.MeshSizeExtendFromBoundary = 1;
Mesh.Algorithm = 6;   // Frontal-Delaunay for the disks
Mesh.Algorithm3D = 1; // Delaunay for the tetrahedra
Mesh.ElementOrder = 1;
Mesh.RecombineAll = (kind == 1);
Mesh.RecombinationAlgorithm = 1; // blossom
Mesh.SubdivisionAlgorithm = 0;

// Disk of radius disk_radius in the plane z = disk_z; returns its surface tag in disk_surface.
Macro MakeDisk
  p0 = newp;
  Point(p0) = {0, 0, disk_z, h};
  Point(p0 + 1) = {disk_radius, 0, disk_z, h};
  Point(p0 + 2) = {0, disk_radius, disk_z, h};
  Point(p0 + 3) = {-disk_radius, 0, disk_z, h};
  Point(p0 + 4) = {0, -disk_radius, disk_z, h};
  c0 = newc;
  Circle(c0) = {p0 + 1, p0, p0 + 2};
  Circle(c0 + 1) = {p0 + 2, p0, p0 + 3};
  Circle(c0 + 2) = {p0 + 3, p0, p0 + 4};
  Circle(c0 + 3) = {p0 + 4, p0, p0 + 1};
  loop = newll;
  Curve Loop(loop) = {c0, c0 + 1, c0 + 2, c0 + 3};
  disk_surface = news;
  Plane Surface(disk_surface) = {loop};
  If (kind == 1)
    Recombine Surface{disk_surface};
  EndIf
Return

// Extrudes surface layer_base by layer_thickness along +z; returns the extrusion list in layer[]
// (layer[0] = top surface, layer[1] = volume, layer[2..] = lateral surfaces).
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
disk_z = 0; disk_radius = diameter / 2;
Call MakeDisk;
front = disk_surface;
layer_base = front; layer_thickness = marble1_thickness;
Call ExtrudeLayer;
marble1_top = layer[0]; marble1 = layer[1];
layer_base = marble1_top; layer_thickness = marble2_thickness;
Call ExtrudeLayer;
marble2_top = layer[0]; marble2 = layer[1];
layer_base = marble2_top; layer_thickness = pmma_thickness;
Call ExtrudeLayer;
pmma = layer[1];

// Flyer: its own disk, a gap upstream of the specimen front.
disk_z = -gap - flyer_thickness; disk_radius = flyer_diameter / 2;
Call MakeDisk;
// Same disk mesh as the specimen front, so the extruded flyer front faces the specimen node for
// node (the continuum's contact pairs nodes).
If (flyer_diameter == diameter)
  Periodic Surface{disk_surface} = {front} Translate{0, 0, disk_z};
EndIf
layer_base = disk_surface; layer_thickness = flyer_thickness;
Call ExtrudeLayer;
flyer_front = layer[0]; flyer = layer[1];

Physical Volume("flyer") = {flyer};
Physical Volume("marble1") = {marble1};
Physical Volume("marble2") = {marble2};
Physical Volume("pmma") = {pmma};
Physical Surface("gauge_plane_1") = {marble1_top};
Physical Surface("gauge_plane_2") = {marble2_top};
Physical Surface("impact_face") = {flyer_front};
Physical Surface("specimen_front") = {front};
