// Paper Fig. 11: a fish 1.3 m long along z (body 0.28 m thick in x, 0.4 m
// high in y; a tail of two lobes, a dorsal fin), built from OpenCASCADE
// ellipsoids, its snout at z = 0.5; the whole boundary has id 0. Meshed
// by Gmsh when the program starts (tetrahedra, or hexahedra with
// Geometry/Script cell type).
SetFactory("OpenCASCADE");
// Body.
Sphere(1) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.14, 0.2, 0.5}} { Volume{1}; }
// Tail lobes, tilted up and down.
Sphere(2) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.04, 0.16, 0.07}} { Volume{2}; }
Rotate {{1, 0, 0}, {0, 0, 0}, -0.6} { Volume{2}; }
Translate {0, 0.1, -0.55} { Volume{2}; }
Sphere(3) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.04, 0.16, 0.07}} { Volume{3}; }
Rotate {{1, 0, 0}, {0, 0, 0}, 0.6} { Volume{3}; }
Translate {0, -0.1, -0.55} { Volume{3}; }
// Dorsal fin.
Sphere(4) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.04, 0.1, 0.2}} { Volume{4}; }
Translate {0, 0.2, -0.05} { Volume{4}; }
BooleanUnion(10) = { Volume{1}; Delete; }{ Volume{2:4}; Delete; };
Physical Volume(0) = {10};
Physical Surface(0) = Boundary{ Volume{10}; };
Mesh.MeshSizeMax = 0.07;
