// A ball holding a cube: two physical volumes (5, 6) and the surfaces (7); for test_cli.py.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Box(2) = {-0.3, -0.3, -0.3, 0.6, 0.6, 0.6};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Physical Volume(5) = {2};
Physical Volume(6) = {3};
Physical Surface(7) = {1, 2, 3, 4, 5, 6, 7};
Mesh.CharacteristicLengthMax = 0.2;
