# The objects that cast contact shadows in contact.rib: a ball resting on
# the ground and a torus standing on its rim.
AttributeBegin
  Translate -0.9 0.7 0
  Sphere 0.7 -0.7 0.7 360
AttributeEnd
AttributeBegin
  Translate 0.9 0.6 0.4
  Rotate 70 0 1 0
  Torus 0.45 0.15 0 360 360
AttributeEnd
