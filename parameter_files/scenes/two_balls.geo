// Two balls of radius 0.5 m, 0.2 m apart along x: two bodies of one mesh
// (physical volumes 1 and 2, their surfaces boundary id 0).
SetFactory("OpenCASCADE");
Sphere(1) = {-0.6, 0, 0, 0.5};
Sphere(2) = {0.6, 0, 0, 0.5};
Physical Volume(1) = {1};
Physical Volume(2) = {2};
Physical Surface(0) = Boundary{ Volume{1, 2}; };
Mesh.MeshSizeMax = 0.15;
