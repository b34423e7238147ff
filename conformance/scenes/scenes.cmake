# The list of image scenes. Thresholds are strict unless a comment cites the GL 1.1
# rule that lets two conforming implementations differ.
pgl_add_scene(primitives)
