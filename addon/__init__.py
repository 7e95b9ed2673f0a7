"""PathPace: exact splines, arc-length re-parametrization and eased, oriented motion along paths.

This file only registers. It imports nothing from bpy at module level, so plain Python can
``import pathpace.splines`` (the bpy-free core) without Blender.
"""

bl_info = {
    "name": "PathPace",
    "author": "PathPace developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Graph Editor > Sidebar > PathPace; 3D Viewport > Sidebar > PathPace",
    "description": "Exact Catmull-Rom / natural cubic F-curves, constant-speed and eased path baking",
    "category": "Animation",
}

_registered_modules = []


def register():
    from .blender import operators, panels, properties

    global _registered_modules
    _registered_modules = [properties, operators, panels]
    for module in _registered_modules:
        module.register()


def unregister():
    for module in reversed(_registered_modules):
        module.unregister()
    _registered_modules.clear()
