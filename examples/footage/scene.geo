# The ground, a ball and a box, shared by every frame of footage.rib.
Polygon "P" [-20 0 -20   -20 0 20   20 0 20   20 0 -20]
AttributeBegin
  Translate -1 1 0
  Sphere 1 -1 1 360
AttributeEnd
AttributeBegin
  Translate 1.3 0.6 0.6
  Rotate 30 0 1 0
  Scale 0.6 0.6 0.6
  PointsPolygons [4 4 4 4 4 4]
    [0 2 3 1   4 5 7 6   0 1 5 4   2 6 7 3   0 4 6 2   1 3 7 5]
    "P" [-1 -1 -1   1 -1 -1   -1 1 -1   1 1 -1
         -1 -1  1   1 -1  1   -1 1  1   1 1  1]
AttributeEnd
