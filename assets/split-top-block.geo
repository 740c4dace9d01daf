// Gmsh source of split-top-block.step: a 2 x 1 x 1 block whose top is split in two at x = 0.8,
// so its front and back faces are mapped with a side vertex (5 vertices, 4 corners).
// Regenerate: gmsh -0 split-top-block.geo
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1, 1};
Point(100) = {0.8, 0, 1};
Point(101) = {0.8, 1, 1};
Line(100) = {100, 101};
BooleanFragments{ Volume{1}; Delete; }{ Curve{100}; Delete; }
Save "split-top-block.step";
