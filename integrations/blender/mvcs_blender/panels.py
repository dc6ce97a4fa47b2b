# The sidebar panels (3D View > Sidebar > mvcs). They only draw; the operators act.
import bpy

from . import tracking


class MVCS_UL_log(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index):
        row = layout.row()
        split = row.split(factor=0.3)
        split.label(text=item.commit[:8])
        split.label(text=item.message)


class _Panel:
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "mvcs"


class MVCS_PT_status(_Panel, bpy.types.Panel):
    bl_label = "mvcs: status and commit"

    def draw(self, context):
        st = context.scene.mvcs
        obj = context.active_object
        col = self.layout.column()
        col.prop(st, "repo_dir")
        col.label(text="Branch: %s" % (st.branch or "?"))
        col.label(text="Changed: %s" % (st.changed or "nothing"))
        if obj is not None and obj.type == "MESH":
            if tracking.tracked_path(obj):
                col.prop(obj, '["%s"]' % tracking.PATH_PROP, text="File")
            else:
                col.operator("mvcs.track")
        col.prop(st, "message")
        row = col.row()
        row.operator("mvcs.commit")
        row.operator("mvcs.refresh", text="", icon="FILE_REFRESH")
        box = col.box()
        box.label(text="Vertex order and n-gons kept")
        box.label(text="Modifiers not applied")
        box.label(text="Not stored: shape keys,")
        box.label(text="skin weights, normals, materials")
        if st.last_report:
            col.label(text=st.last_report)


class MVCS_PT_history(_Panel, bpy.types.Panel):
    bl_label = "mvcs: history"

    def draw(self, context):
        st = context.scene.mvcs
        col = self.layout.column()
        col.template_list("MVCS_UL_log", "", st, "log", st, "log_index", rows=4)
        if 0 <= st.log_index < len(st.log):
            entry = st.log[st.log_index]
            col.label(text="%s, %s" % (entry.author, entry.date))
        row = col.row(align=True)
        row.operator("mvcs.load_version", text="Load beside").mode = "NEW"
        row.operator("mvcs.load_version", text="Replace mesh").mode = "REPLACE"
        row = col.row(align=True)
        row.operator("mvcs.show_changes", text="Show changes")
        row.operator("mvcs.clear_changes", text="Clear")
        if st.diff_summary:
            head, _, counts = st.diff_summary.partition(": ")
            col.label(text=head)
            counts = counts.split(", ")
            for i in range(0, len(counts), 2):
                col.label(text=", ".join(counts[i:i + 2]))
        col.prop(st, "summary_level", slider=True)
        col.operator("mvcs.summarize")
        for line in st.summary_text.split("\n") if st.summary_text else []:
            col.label(text=line)


class MVCS_PT_branches(_Panel, bpy.types.Panel):
    bl_label = "mvcs: branches and merges"

    def draw(self, context):
        st = context.scene.mvcs
        col = self.layout.column()
        col.prop(st, "new_branch")
        row = col.row()
        row.operator("mvcs.switch_branch", text="Switch").create = False
        row.operator("mvcs.switch_branch", text="New branch").create = True
        col.operator("mvcs.merge", text="Merge it here")
        if st.merging:
            col.label(text="Merge in progress")
            for c in st.conflicts:
                row = col.row()
                row.label(text="%s #%d (%s)" % (c.path, c.number, c.choice or "open"))
                op = row.operator("mvcs.keep", text="Keep ours")
                op.path, op.number, op.side = c.path, c.number, "ours"
                op = row.operator("mvcs.keep", text="Keep theirs")
                op.path, op.number, op.side = c.path, c.number, "theirs"
            row = col.row()
            row.operator("mvcs.merge_continue")
            row.operator("mvcs.merge_abort")


class MVCS_PT_recording(_Panel, bpy.types.Panel):
    bl_label = "mvcs: recording"

    def draw(self, context):
        st = context.scene.mvcs
        if st.recording:
            self.layout.operator("mvcs.record_stop", icon="PAUSE")
        else:
            self.layout.operator("mvcs.record_start", icon="REC")


CLASSES = (MVCS_UL_log, MVCS_PT_status, MVCS_PT_history, MVCS_PT_branches, MVCS_PT_recording)
