"""What an articulated object is: the built-in catalogue, object folders (object.json and a URDF), the
`--task`/`--object` options and a URDF's geometry. Imports nothing else of learn but `learn.common`."""
