"""Texture objects and images (GL 2.1 specification, section 3.8).  (Being built.)"""
