<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="+46"/>
        <source>Inspection workbench for partially submerged marine structures.</source>
        <translation>Inspektionswerkzeug für teilweise getauchte maritime Bauwerke.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Mission directory or folder of scans (PCD, PLY, KITTI .bin).</source>
        <translation>Missionsverzeichnis oder Ordner mit Scans (PCD, PLY, KITTI .bin).</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Open the demo input.</source>
        <translation>Die Demo-Eingabe öffnen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Render the window once the input is shown, save it as PNG and exit.</source>
        <translation>Das Fenster nach dem Laden zeichnen, als PNG speichern und beenden.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show scan N (1-based) first.</source>
        <translation>Zuerst Scan N zeigen (ab 1 gezählt).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Colour points by height, intensity or uniform.</source>
        <translation>Punkte nach height (Höhe), intensity (Intensität) oder uniform (einfarbig) färben.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Window size for the screenshot, e.g. 1280x800.</source>
        <translation>Fenstergröße für das Bildschirmfoto, z. B. 1280x800.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show all scans up to the current one merged.</source>
        <translation>Alle Scans bis zum aktuellen zusammen zeigen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point size in pixels.</source>
        <translation>Punktgröße in Pixeln.</translation>
    </message>
</context>
<context>
    <name>wl::gui::MainWindow</name>
    <message>
        <location filename="../app/gui/main_window.cpp" line="+38"/>
        <source>Scan</source>
        <translation>Scan</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Waterline[*]</source>
        <translation>Waterline[*]</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>No scan loaded</source>
        <translation>Kein Scan geladen</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open Mission or Scan Folder...</source>
        <translation>Mission oder Scan-Ordner &amp;öffnen ...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reset View</source>
        <translation>Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Next Scan</source>
        <translation>&amp;Nächster Scan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Previous Scan</source>
        <translation>&amp;Vorheriger Scan</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About Waterline</source>
        <translation>Ü&amp;ber Waterline</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About Waterline</source>
        <translation>Über Waterline</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Waterline %1&lt;/b&gt;&lt;p&gt;Inspection workbench for partially submerged marine structures.&lt;/p&gt;&lt;p&gt;Viewport: drag to rotate, middle-drag or Shift-drag to pan, wheel or right-drag to zoom, &lt;b&gt;r&lt;/b&gt; resets the view, &lt;b&gt;p&lt;/b&gt; picks the point under the cursor.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Waterline %1&lt;/b&gt;&lt;p&gt;Inspektionswerkzeug für teilweise getauchte maritime Bauwerke.&lt;/p&gt;&lt;p&gt;Ansicht: Ziehen dreht, mittlere Taste oder Umschalt+Ziehen verschiebt, Mausrad oder rechte Taste zoomt, &lt;b&gt;r&lt;/b&gt; setzt die Ansicht zurück, &lt;b&gt;p&lt;/b&gt; wählt den Punkt unter dem Zeiger.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Display</source>
        <translation>Darstellung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour by </source>
        <translation>Färben nach </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intensity</source>
        <translation>Intensität</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Single colour</source>
        <translation>Einfarbig</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Viridis</source>
        <translation>Viridis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inferno</source>
        <translation>Inferno</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cool-warm</source>
        <translation>Kalt-warm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Grey</source>
        <translation>Grau</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Point size </source>
        <translation>Punktgröße </translation>
    </message>
    <message>
        <location line="+6"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>All scans so far</source>
        <translation>Alle bisherigen Scans</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show scans 1..current merged (raw, unregistered) instead of the current scan only</source>
        <translation>Scans 1 bis zum aktuellen zusammen zeigen (roh, nicht registriert) statt nur des aktuellen Scans</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1[*] - Waterline</source>
        <translation>%1[*] – Waterline</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open Mission or Scan Folder</source>
        <translation>Mission oder Scan-Ordner öffnen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cannot open %1:
%2</source>
        <translation>%1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%L1 points</source>
        <translation>%L1 Punkte</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source> from %n scan(s)</source>
        <translation>
            <numerusform> aus %n Scan</numerusform>
            <numerusform> aus %n Scans</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>, %n scan(s) over the memory budget not shown</source>
        <translation>
            <numerusform>, %n Scan über dem Speicherbudget nicht gezeigt</numerusform>
            <numerusform>, %n Scans über dem Speicherbudget nicht gezeigt</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (no intensity in this scan)</source>
        <translation> (dieser Scan hat keine Intensität)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Scan %1 not shown</source>
        <translation>Scan %1 nicht angezeigt</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>picked (%1, %2, %3) m</source>
        <translation>gewählt (%1, %2, %3) m</translation>
    </message>
</context>
<context>
    <name>wl::gui::ProjectDocument</name>
    <message>
        <location filename="../app/gui/project_document.cpp" line="+38"/>
        <source>Change point size</source>
        <translation>Punktgröße ändern</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Change colouring</source>
        <translation>Färbung ändern</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Change colour map</source>
        <translation>Farbskala ändern</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Show all scans</source>
        <translation>Alle Scans zeigen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show current scan</source>
        <translation>Aktuellen Scan zeigen</translation>
    </message>
</context>
<context>
    <name>wl::gui::ScanPanel</name>
    <message>
        <location filename="../app/gui/scan_panel.cpp" line="+20"/>
        <source>Scan</source>
        <translation>Scan</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Scan shown in the view (Page Up / Page Down step through scans)</source>
        <translation>In der Ansicht gezeigter Scan (Bild auf / Bild ab blättern durch die Scans)</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>of %1</source>
        <translation>von %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>t = %1 s  %2</source>
        <translation>t = %1 s  %2</translation>
    </message>
</context>
<context>
    <name>wl::widgets::CloudLayer</name>
    <message>
        <location filename="../widgets/cloud_layer.cpp" line="+189"/>
        <source>height [m]</source>
        <translation>Höhe [m]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>intensity</source>
        <translation>Intensität</translation>
    </message>
</context>
<context>
    <name>wl::widgets::OccupancyLayer</name>
    <message>
        <location filename="../widgets/occupancy_layer.cpp" line="+52"/>
        <source>P(occupied)</source>
        <translation>P(belegt)</translation>
    </message>
</context>
<context>
    <name>wl::widgets::ParameterPanel</name>
    <message>
        <location filename="../widgets/parameter_panel.cpp" line="+33"/>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <location line="+157"/>
        <source>comma-separated values</source>
        <translation>durch Kommas getrennte Werte</translation>
    </message>
</context>
</TS>
