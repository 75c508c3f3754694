// The character of Paper Fig. 7 (fig7_character.geo: torso, head, arms and
// legs as OpenCASCADE ellipsoids) lying on its back, 5 cm over the floor
// z = 0 (its 0.8 m depth now along z, from 0.05 to 0.85 m), for the pile
// of characters (pile_of_characters.prm places copies of it above).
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
BooleanUnion(10) = { Volume{1}; Delete; }{ Volume{2:6}; Delete; };
Rotate {{1, 0, 0}, {0, 0, 0}, Pi / 2} { Volume{10}; }
Translate {0, 0, 0.45} { Volume{10}; }
Physical Volume(0) = {10};
Physical Surface(0) = Boundary{ Volume{10}; };
Mesh.MeshSizeMax = 0.25;
