// Paper Fig. 10: the character of fig7_character.geo (torso, head, arms
// and legs as OpenCASCADE ellipsoids) with a short cylinder on the head, a
// handle whose top disc (boundary id 1) pulls the character up through the
// gears; the rest of the boundary has id 0. Meshed by Gmsh when the
// program starts (tetrahedra, or hexahedra with Geometry/Script cell type).
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.55, 0.4, 0.8}} { Volume{1}; }
Sphere(2) = {0, 0, 1.05, 0.38};
Sphere(3) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.7, 0.16, 0.16}} { Volume{3}; }
Translate {0.6, 0, 0.35} { Volume{3}; }
Sphere(4) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.7, 0.16, 0.16}} { Volume{4}; }
Translate {-0.6, 0, 0.35} { Volume{4}; }
Sphere(5) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.2, 0.2, 0.6}} { Volume{5}; }
Translate {0.25, 0, -0.85} { Volume{5}; }
Sphere(6) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.2, 0.2, 0.6}} { Volume{6}; }
Translate {-0.25, 0, -0.85} { Volume{6}; }
// The handle: radius 0.1 from inside the head up to z = 1.6.
Cylinder(7) = {0, 0, 1.3, 0, 0, 0.3, 0.1};
BooleanUnion(10) = { Volume{1}; Delete; }{ Volume{2:7}; Delete; };
all[] = Boundary{ Volume{10}; };
top[] = Surface In BoundingBox{-0.11, -0.11, 1.59, 0.11, 0.11, 1.61};
rest[] = all[];
rest[] -= top[];
Physical Volume(0) = {10};
Physical Surface(0) = {rest[]};
Physical Surface(1) = {top[]};
Mesh.MeshSizeMax = 0.25;
