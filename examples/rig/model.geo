# The model of rig.rib: the Utah teapot (z up, turned to stand on the
# ground y = 0), red, on a grey ground; each frame gives the surface.
AttributeBegin
  Color [0.5 0.5 0.5]
  Polygon "P" [-20 0 -20   -20 0 20   20 0 20   20 0 -20] "constant float Ks" [0.1]
AttributeEnd
AttributeBegin
  Color [0.7 0.12 0.08]
  Rotate -90 1 0 0
  Scale 0.5 0.5 0.5
  Geometry "teapot"
AttributeEnd
