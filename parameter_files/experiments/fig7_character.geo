SetFactory("OpenCASCADE");
// body, head, arms, legs: ellipsoids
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
BooleanUnion(10) = { Volume{1}; Delete; }{ Volume{2:6}; Delete; };
Physical Volume(0) = {10};
Physical Surface(0) = Boundary{ Volume{10}; };
Mesh.MeshSizeMax = 0.25;
