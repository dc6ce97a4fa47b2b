# Add-on preferences: where the mvcs binary is, and whether saving the .blend commits.
import bpy

from .mvcs_cli import find_binary


class MvcsPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    mvcs_binary: bpy.props.StringProperty(
        name="mvcs binary", subtype="FILE_PATH", default="",
        description="Path of the mvcs executable; empty: find mvcs on PATH")
    commit_on_save: bpy.props.BoolProperty(
        name="Commit on save", default=False,
        description="Saving the .blend commits the tracked meshes (message \"Save NAME.blend\")")

    def draw(self, context):
        self.layout.prop(self, "mvcs_binary")
        self.layout.prop(self, "commit_on_save")


def preferences(context=None):
    context = context or bpy.context
    return context.preferences.addons[__package__].preferences


def binary(context=None):
    return find_binary(preferences(context).mvcs_binary)
