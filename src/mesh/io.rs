//! Mesh file I/O: OBJ and OFF read/write, PLY write. (Filled in below.)
