<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="de_DE">
<context>
    <name>demo</name>
    <message>
        <location filename="../app/gui/demo_source.cpp" line="+24" />
        <source>Simulating the demo mission...</source>
        <translation>Demo-Mission wird simuliert ...</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Waterline demo</source>
        <translation>Waterline-Demo</translation>
    </message>
</context>
<context>
    <name>language</name>
    <message>
        <location filename="../app/gui/language.cpp" line="+15" />
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="+115" />
        <source>Inspection workbench for partially submerged marine structures.</source>
        <translation>Inspektionswerkzeug für teilweise getauchte maritime Bauwerke.</translation>
    </message>
    <message>
        <location line="-70" />
        <source>Open the demo input.</source>
        <translation>Die Demo-Eingabe öffnen.</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Render the window once the input is shown, save it as PNG and exit.</source>
        <translation>Das Fenster nach dem Laden zeichnen, als PNG speichern und beenden.</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Show scan N (1-based) first.</source>
        <translation>Zuerst Scan N zeigen (ab 1 gezählt).</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Colour points by height, intensity or uniform.</source>
        <translation>Punkte nach height (Höhe), intensity (Intensität) oder uniform (einfarbig) färben.</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Window size for the screenshot, e.g. 1280x800.</source>
        <translation>Fenstergröße für das Bildschirmfoto, z. B. 1280x800.</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Show all scans up to the current one merged.</source>
        <translation>Alle Scans bis zum aktuellen zusammen zeigen.</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Point size in pixels.</source>
        <translation>Punktgröße in Pixeln.</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Reconstruct the input in the background once it is open (always on with --demo).</source>
        <translation>Die Eingabe nach dem Öffnen im Hintergrund rekonstruieren (mit --demo immer).</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Show only these layers of the Layers dock (comma list of scan, map, dense, trajectory, occupancy, mesh, tuning).</source>
        <translation>Nur diese Ebenen des Ebenen-Docks zeigen (durch Komma getrennt: scan, map, dense, trajectory, occupancy, mesh, tuning).</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Occupied threshold slider of the voxels, in [0, 1].</source>
        <translation>Schwellenwert-Regler für belegte Voxel, in [0, 1].</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Camera preset: iso, top or side.</source>
        <translation>Kameravorgabe: iso, top oder side.</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Point the camera at these layers, shown or not (default: the visible ones).</source>
        <translation>Die Kamera auf diese Ebenen richten, ob sichtbar oder nicht (Vorgabe: die sichtbaren).</translation>
    </message>
    <message>
        <location line="+5" />
        <source>The map's z axis points down (LiDAR mounted upside down, as on the simulated kayak): views look from -z.</source>
        <translation>Die z-Achse der Karte zeigt nach unten (LiDAR kopfüber montiert wie auf dem simulierten Kajak): Ansichten blicken von -z.</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Colour the dense cloud, occupancy and mesh layers by source: LiDAR blue, sonar red, voxels of both amber.</source>
        <translation>Dichte Wolke, Belegung und Netz nach Quelle färben: LiDAR blau, Sonar rot, Voxel beider bernsteinfarben.</translation>
    </message>
    <message>
        <location line="+5" />
        <source>With --screenshot: save only the 3-D view, cropped to what is drawn.</source>
        <translation>Mit --screenshot: nur die 3-D-Ansicht speichern, auf das Gezeichnete zugeschnitten.</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Language of this run: en, de or system (default: the choice of Edit &gt; Preferences, else the system's).</source>
        <translation>Sprache dieses Laufs: en, de oder system (Vorgabe: die Wahl unter Bearbeiten &gt; Einstellungen, sonst die des Systems).</translation>
    </message>
    <message>
        <location line="+12" />
        <source>Project file (.wlproj), mission directory, folder of scans (PCD, PLY, KITTI .bin) or reconstruction result folder.</source>
        <translation>Projektdatei (.wlproj), Missionsverzeichnis, Ordner mit Scans (PCD, PLY, KITTI .bin) oder Ergebnisordner einer Rekonstruktion.</translation>
    </message>
</context>
<context>
    <name>wl::gui</name>
    <message>
        <location filename="../app/gui/reconstruction_result.cpp" line="+170" />
        <source>%1 poses</source>
        <translation>%1 Posen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1 rejected</source>
        <translation>%1 verworfen</translation>
    </message>
    <message>
        <location line="+2" />
        <source>track lost %1 time(s), %2 % tracked</source>
        <translation>Spur %1-mal verloren, %2 % verfolgt</translation>
    </message>
    <message>
        <location line="+3" />
        <source>map %1 points</source>
        <translation>Karte %1 Punkte</translation>
    </message>
    <message>
        <location line="+2" />
        <source>dense %1 points</source>
        <translation>dicht %1 Punkte</translation>
    </message>
    <message>
        <location line="+1" />
        <source> (%1 shown)</source>
        <translation> (%1 gezeigt)</translation>
    </message>
    <message>
        <location line="+3" />
        <source>%1 voxels</source>
        <translation>%1 Voxel</translation>
    </message>
    <message>
        <location line="+1" />
        <source>mesh %1 faces</source>
        <translation>Netz %1 Dreiecke</translation>
    </message>
    <message>
        <location line="+3" />
        <source>ran: %1</source>
        <translation>gelaufen: %1</translation>
    </message>
    <message>
        <location line="+1" />
        <source>cached: %1</source>
        <translation>aus dem Cache: %1</translation>
    </message>
</context>
<context>
    <name>wl::gui::ExtrinsicsPanel</name>
    <message>
        <location filename="../app/gui/extrinsics_panel.cpp" line="+150" />
        <location line="+234" />
        <location line="+148" />
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="-382" />
        <location line="+234" />
        <location line="+148" />
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="-382" />
        <location line="+234" />
        <location line="+148" />
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="-382" />
        <source>Roll</source>
        <translation>Rollen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Yaw</source>
        <translation>Gieren</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Clock offset</source>
        <translation>Uhrversatz</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+382" />
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="-382" />
        <location line="+1" />
        <location line="+381" />
        <location line="+1" />
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="-382" />
        <location line="+382" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-380" />
        <source>Sonar position in the LiDAR frame: x (m)</source>
        <translation>Sonarposition im LiDAR-Rahmen: x (m)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar position in the LiDAR frame: y (m)</source>
        <translation>Sonarposition im LiDAR-Rahmen: y (m)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar position in the LiDAR frame: z (m)</source>
        <translation>Sonarposition im LiDAR-Rahmen: z (m)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar roll relative to the LiDAR frame (degrees)</source>
        <translation>Rollwinkel des Sonars zum LiDAR-Rahmen (Grad)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar pitch relative to the LiDAR frame (degrees)</source>
        <translation>Nickwinkel des Sonars zum LiDAR-Rahmen (Grad)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar yaw relative to the LiDAR frame (degrees)</source>
        <translation>Gierwinkel des Sonars zum LiDAR-Rahmen (Grad)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Added to every ping time before its pose is looked up (s)</source>
        <translation>Wird zu jeder Ping-Zeit addiert, bevor deren Pose nachgeschlagen wird (s)</translation>
    </message>
    <message>
        <location line="+10" />
        <source>The slider spans %1 either side of the value it started from</source>
        <translation>Der Regler reicht %1 zu beiden Seiten des Ausgangswerts</translation>
    </message>
    <message>
        <location line="+33" />
        <source>How far the sonar's detections lie from the LiDAR's vertical faces continued below the water (docs/sonar.md "Consistency score"): the RMS of the residuals, each capped, over the detections that have a face near. Lower is better.</source>
        <translation>Wie weit die Sonar-Detektionen von den senkrechten Flächen des LiDAR liegen, unter Wasser fortgesetzt (docs/sonar.md "Consistency score"): der RMS der begrenzten Residuen über die Detektionen mit einer Fläche in der Nähe. Kleiner ist besser.</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Write the values shown into the reconstruction parameters and the project's extrinsics history; Reconstruct then rebuilds the sonar part with them</source>
        <translation>Die gezeigten Werte in die Rekonstruktionsparameter und die Extrinsik-Historie des Projekts schreiben; Rekonstruieren baut dann den Sonar-Teil damit neu</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Store as B</source>
        <translation>Als B merken</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Keep the values shown as set B, to compare with set A</source>
        <translation>Die gezeigten Werte als Satz B behalten, zum Vergleich mit Satz A</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+190" />
        <source>Show B</source>
        <translation>B zeigen</translation>
    </message>
    <message>
        <location line="-182" />
        <source>Refine automatically</source>
        <translation>Automatisch verfeinern</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Fit the extrinsics and the clock offset to the LiDAR model in the background, starting from the values shown (waterline-cli calibrate)</source>
        <translation>Extrinsik und Uhrversatz im Hintergrund an das LiDAR-Modell anpassen, ausgehend von den gezeigten Werten (waterline-cli calibrate)</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Stop the running refinement</source>
        <translation>Die laufende Verfeinerung anhalten</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Apply refined</source>
        <translation>Verfeinerte übernehmen</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Show the refined values and apply them, recorded as refined in the project's extrinsics history</source>
        <translation>Die verfeinerten Werte zeigen und übernehmen, in der Extrinsik-Historie des Projekts als verfeinert vermerkt</translation>
    </message>
    <message>
        <location line="+32" />
        <source>Refinement failed: %1</source>
        <translation>Verfeinerung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Refinement cancelled.</source>
        <translation>Verfeinerung abgebrochen.</translation>
    </message>
    <message>
        <location line="+17" />
        <source>Store a set as B first</source>
        <translation>Zuerst einen Satz als B merken</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Switch between set A and set B</source>
        <translation>Zwischen Satz A und Satz B wechseln</translation>
    </message>
    <message>
        <location line="+16" />
        <source>Open or reconstruct a result in combined mode (LiDAR and sonar) to tune the sonar extrinsics against it.</source>
        <translation>Ein Ergebnis im kombinierten Modus (LiDAR und Sonar) öffnen oder rekonstruieren, um die Sonar-Extrinsik daran abzustimmen.</translation>
    </message>
    <message>
        <location line="+4" />
        <source>This result has no sonar stage: reconstruct the mission in combined mode to tune the sonar extrinsics.</source>
        <translation>Dieses Ergebnis hat keine Sonar-Stufe: die Mission im kombinierten Modus rekonstruieren, um die Sonar-Extrinsik abzustimmen.</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Cannot tune the sonar extrinsics of this result: %1</source>
        <translation>Die Sonar-Extrinsik dieses Ergebnisses kann nicht abgestimmt werden: %1</translation>
    </message>
    <message>
        <location line="+14" />
        <source>%L1 sonar detections re-projected against %L2 LiDAR faces. Drag a slider: the "Sonar (tuning)" layer and the score follow.</source>
        <translation>%L1 Sonar-Detektionen gegen %L2 LiDAR-Flächen neu projiziert. Einen Regler ziehen: die Ebene "Sonar (Abstimmung)" und die Bewertung folgen.</translation>
    </message>
    <message>
        <location line="+50" />
        <location line="+148" />
        <source>roll</source>
        <translation>Rollen</translation>
    </message>
    <message>
        <location line="-147" />
        <location line="+148" />
        <source>pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <location line="-148" />
        <location line="+148" />
        <source>yaw</source>
        <translation>Gieren</translation>
    </message>
    <message>
        <location line="-148" />
        <location line="+148" />
        <source>clock offset</source>
        <translation>Uhrversatz</translation>
    </message>
    <message>
        <location line="-147" />
        <source>Tune sonar %1</source>
        <translation>Sonar abstimmen: %1</translation>
    </message>
    <message>
        <location line="+26" />
        <source>Show A</source>
        <translation>A zeigen</translation>
    </message>
    <message>
        <location line="+35" />
        <source>Score: %1 m (RMS of the capped residuals)
Median residual: %2 m
%L3 of %L4 detections near a LiDAR face (%5 %), %6 % of those within %7 m</source>
        <translation>Bewertung: %1 m (RMS der begrenzten Residuen)
Median der Residuen: %2 m
%L3 von %L4 Detektionen nahe einer LiDAR-Fläche (%5 %), davon %6 % innerhalb %7 m</translation>
    </message>
    <message>
        <location line="+14" />
        <source>%1: not stored</source>
        <translation>%1: nicht gemerkt</translation>
    </message>
    <message>
        <location line="+2" />
        <source>%1: %2 m</source>
        <translation>%1: %2 m</translation>
    </message>
    <message>
        <location line="+6" />
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <location line="+0" />
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Store sonar extrinsics as B</source>
        <translation>Sonar-Extrinsik als B merken</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Show sonar extrinsics B</source>
        <translation>Sonar-Extrinsik B zeigen</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Show sonar extrinsics A</source>
        <translation>Sonar-Extrinsik A zeigen</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Apply sonar extrinsics</source>
        <translation>Sonar-Extrinsik übernehmen</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Apply refined sonar extrinsics</source>
        <translation>Verfeinerte Sonar-Extrinsik übernehmen</translation>
    </message>
    <message>
        <location line="+21" />
        <source>Record sonar extrinsics</source>
        <translation>Sonar-Extrinsik aufzeichnen</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Refining...</source>
        <translation>Wird verfeinert ...</translation>
    </message>
    <message>
        <location line="+12" />
        <source>Refined in %1 iterations (%2 s): LiDAR residual RMS %3 m -&gt; %4 m.</source>
        <translation>In %1 Iterationen verfeinert (%2 s): RMS der LiDAR-Residuen %3 m -&gt; %4 m.</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Did not converge in %1 iterations (%2 s): LiDAR residual RMS %3 m -&gt; %4 m.</source>
        <translation>In %1 Iterationen nicht konvergiert (%2 s): RMS der LiDAR-Residuen %3 m -&gt; %4 m.</translation>
    </message>
    <message>
        <location line="+10" />
        <source>%1: %2 ± %3%4</source>
        <translation>%1: %2 ± %3%4</translation>
    </message>
    <message>
        <location line="+6" />
        <source>%1: %2%3, not constrained (kept)</source>
        <translation>%1: %2%3, nicht bestimmt (beibehalten)</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Not constrained: %1. %2</source>
        <translation>Nicht bestimmt: %1. %2</translation>
    </message>
</context>
<context>
    <name>wl::gui::LayersPanel</name>
    <message>
        <location filename="../app/gui/layers_panel.cpp" line="+28" />
        <source>Colour by source (LiDAR blue, sonar red, both amber)</source>
        <translation>Nach Quelle färben (LiDAR blau, Sonar rot, beide bernsteinfarben)</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Occupied-probability threshold: voxels with P(occupied) at or above it are drawn. A display filter; the occupancy_threshold parameter decides what is exported.</source>
        <translation>Schwelle der Belegungswahrscheinlichkeit: Voxel mit P(belegt) auf oder über ihr werden gezeichnet. Ein Anzeigefilter; was exportiert wird, entscheidet der Parameter occupancy_threshold.</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Dense cloud, occupancy and mesh by the sensor behind each point, voxel and vertex (combined mode): above the water the LiDAR, below it the sonar.</source>
        <translation>Dichte Wolke, Belegung und Netz nach dem Sensor hinter jedem Punkt, Voxel und Eckpunkt (kombinierter Modus): über Wasser das LiDAR, darunter das Sonar.</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Occupied threshold</source>
        <translation>Belegt-Schwelle</translation>
    </message>
    <message>
        <location line="+80" />
        <source>%L1 points, raw</source>
        <translation>%L1 Punkte, roh</translation>
    </message>
    <message>
        <location line="+8" />
        <source>No occupancy.ply in this result.</source>
        <translation>Dieses Ergebnis enthält keine occupancy.ply.</translation>
    </message>
    <message>
        <location line="+3" />
        <source>occupancy.ply holds the voxels with P &gt;= %1 only; lower the occupancy_threshold parameter and Reconstruct to see the others (only the export re-runs).</source>
        <translation>occupancy.ply enthält nur die Voxel mit P &gt;= %1; für die übrigen den Parameter occupancy_threshold senken und Rekonstruieren (nur der Export läuft erneut).</translation>
    </message>
    <message>
        <location line="+4" />
        <source>%L1 of %L2 voxels at P &gt;= %3</source>
        <translation>%L1 von %L2 Voxeln mit P &gt;= %3</translation>
    </message>
</context>
<context>
    <name>wl::gui::MainWindow</name>
    <message>
        <location filename="../app/gui/main_window.cpp" line="+53" />
        <source>Scan</source>
        <translation>Scan</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Waterline[*]</source>
        <translation>Waterline[*]</translation>
    </message>
    <message>
        <location line="+28" />
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <location line="+9" />
        <source>No scan loaded</source>
        <translation>Kein Scan geladen</translation>
    </message>
    <message>
        <location line="+18" />
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Open Reconstruction &amp;Result Folder...</source>
        <translation>&amp;Ergebnisordner einer Rekonstruktion öffnen ...</translation>
    </message>
    <message>
        <location line="+5" />
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+3" />
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+2" />
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location line="+5" />
        <source>&amp;Preferences...</source>
        <translation>&amp;Einstellungen ...</translation>
    </message>
    <message>
        <location line="+7" />
        <location line="+61" />
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="-60" />
        <source>&amp;Reset View</source>
        <translation>Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&amp;Next Scan</source>
        <translation>&amp;Nächster Scan</translation>
    </message>
    <message>
        <location line="+3" />
        <source>&amp;Previous Scan</source>
        <translation>&amp;Vorheriger Scan</translation>
    </message>
    <message>
        <location line="+4" />
        <source>&amp;Measure</source>
        <translation>&amp;Messen</translation>
    </message>
    <message>
        <location line="+5" />
        <source>&amp;Reconstruction</source>
        <translation>&amp;Rekonstruktion</translation>
    </message>
    <message>
        <location line="+3" />
        <source>&amp;Cancel Reconstruction</source>
        <translation>Rekonstruktion &amp;abbrechen</translation>
    </message>
    <message>
        <location line="+5" />
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&amp;About Waterline</source>
        <translation>Ü&amp;ber Waterline</translation>
    </message>
    <message>
        <location line="+1" />
        <source>About Waterline</source>
        <translation>Über Waterline</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&lt;b&gt;Waterline %1&lt;/b&gt;&lt;p&gt;Inspection workbench for partially submerged marine structures.&lt;/p&gt;&lt;p&gt;Viewport: drag to rotate, middle-drag or Shift-drag to pan, wheel or right-drag to zoom, &lt;b&gt;r&lt;/b&gt; resets the view, &lt;b&gt;p&lt;/b&gt; picks the point under the cursor.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Waterline %1&lt;/b&gt;&lt;p&gt;Inspektionswerkzeug für teilweise getauchte maritime Bauwerke.&lt;/p&gt;&lt;p&gt;Ansicht: Ziehen dreht, mittlere Taste oder Umschalt+Ziehen verschiebt, Mausrad oder rechte Taste zoomt, &lt;b&gt;r&lt;/b&gt; setzt die Ansicht zurück, &lt;b&gt;p&lt;/b&gt; wählt den Punkt unter dem Zeiger.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Reconstruct</source>
        <translation>Rekonstruieren</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Measurements</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Extrinsics</source>
        <translation>Extrinsik</translation>
    </message>
    <message>
        <location line="+45" />
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location line="+23" />
        <source>Cannot open result %1: %2</source>
        <translation>Ergebnis %1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Open Reconstruction Result Folder</source>
        <translation>Ergebnisordner einer Rekonstruktion öffnen</translation>
    </message>
    <message>
        <location line="+22" />
        <source>Display</source>
        <translation>Darstellung</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Colour by </source>
        <translation>Färben nach </translation>
    </message>
    <message>
        <location line="+3" />
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Intensity</source>
        <translation>Intensität</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Single colour</source>
        <translation>Einfarbig</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Viridis</source>
        <translation>Viridis</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Inferno</source>
        <translation>Inferno</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cool-warm</source>
        <translation>Kalt-warm</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Grey</source>
        <translation>Grau</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Point size </source>
        <translation>Punktgröße </translation>
    </message>
    <message>
        <location line="+6" />
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+3" />
        <source>All scans so far</source>
        <translation>Alle bisherigen Scans</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Show scans 1..current merged (raw, unregistered) instead of the current scan only</source>
        <translation>Scans 1 bis zum aktuellen zusammen zeigen (roh, nicht registriert) statt nur des aktuellen Scans</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Measure</source>
        <translation>Messen</translation>
    </message>
    <message>
        <location line="+28" />
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location line="-88" />
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Cannot open %1:
%2</source>
        <translation>%1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <location line="+115" />
        <source>%L1 points</source>
        <translation>%L1 Punkte</translation>
    </message>
    <message numerus="yes">
        <location line="+2" />
        <source> from %n scan(s)</source>
        <translation>
            <numerusform> aus %n Scan</numerusform>
            <numerusform> aus %n Scans</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2" />
        <source>, %n scan(s) over the memory budget not shown</source>
        <translation>
            <numerusform>, %n Scan über dem Speicherbudget nicht gezeigt</numerusform>
            <numerusform>, %n Scans über dem Speicherbudget nicht gezeigt</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3" />
        <source> (no intensity in this scan)</source>
        <translation> (dieser Scan hat keine Intensität)</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Scan %1 not shown</source>
        <translation>Scan %1 nicht angezeigt</translation>
    </message>
    <message>
        <location line="+20" />
        <source>picked (%1, %2, %3) m</source>
        <translation>gewählt (%1, %2, %3) m</translation>
    </message>
</context>
<context>
    <name>wl::gui::MeasureTool</name>
    <message>
        <location filename="../app/gui/measure_tool.cpp" line="+22" />
        <source>&amp;Measure</source>
        <translation>&amp;Messen</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Measure in the 3-D view: click points of the shown cloud or mesh (M)</source>
        <translation>In der 3-D-Ansicht messen: Punkte der gezeigten Wolke oder des Netzes anklicken (M)</translation>
    </message>
    <message>
        <location line="+8" />
        <source>&amp;Point Coordinates</source>
        <translation>&amp;Punktkoordinaten</translation>
    </message>
    <message>
        <location line="+1" />
        <source>One click: the point's coordinates in the map frame</source>
        <translation>Ein Klick: die Koordinaten des Punktes im Kartensystem</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&amp;Distance</source>
        <translation>&amp;Abstand</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Two clicks: the distance between them, with its x, y and z parts</source>
        <translation>Zwei Klicks: der Abstand dazwischen, mit seinen x-, y- und z-Anteilen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Poly&amp;line Length</source>
        <translation>&amp;Linienzuglänge</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Clicks along a path; double-click or Enter ends it</source>
        <translation>Klicks entlang eines Weges; Doppelklick oder Eingabe beendet ihn</translation>
    </message>
    <message>
        <location line="+17" />
        <source>Measuring off</source>
        <translation>Messen aus</translation>
    </message>
    <message>
        <location line="+20" />
        <source>Measure point: click a point in the view (Esc ends)</source>
        <translation>Punkt messen: einen Punkt in der Ansicht anklicken (Esc beendet)</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Measure distance: click the first point (Esc ends)</source>
        <translation>Abstand messen: den ersten Punkt anklicken (Esc beendet)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Measure distance: click the second point (Esc cancels)</source>
        <translation>Abstand messen: den zweiten Punkt anklicken (Esc bricht ab)</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Measure polyline: click its points, double-click or Enter ends it (Esc cancels)</source>
        <translation>Linienzug messen: seine Punkte anklicken, Doppelklick oder Eingabe beendet ihn (Esc bricht ab)</translation>
    </message>
    <message>
        <location line="+11" />
        <source>No point there: click on the shown cloud or mesh</source>
        <translation>Dort ist kein Punkt: auf die gezeigte Wolke oder das Netz klicken</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Picked (%1, %2, %3) m. %4</source>
        <translation>Gewählt (%1, %2, %3) m. %4</translation>
    </message>
    <message>
        <location line="+10" />
        <source>A polyline needs at least two points</source>
        <translation>Ein Linienzug braucht mindestens zwei Punkte</translation>
    </message>
    <message>
        <location line="+18" />
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+53" />
        <source>Measurement cancelled. %1</source>
        <translation>Messung abgebrochen. %1</translation>
    </message>
</context>
<context>
    <name>wl::gui::MeasurementModel</name>
    <message>
        <location filename="../app/gui/measurements.cpp" line="+18" />
        <source>Add measurement %1</source>
        <translation>Messung %1 hinzufügen</translation>
    </message>
    <message>
        <location line="+16" />
        <source>Delete measurement %1</source>
        <translation>Messung %1 löschen</translation>
    </message>
    <message>
        <location line="+16" />
        <source>Rename measurement %1</source>
        <translation>Messung %1 umbenennen</translation>
    </message>
    <message>
        <location line="+42" />
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Distance</source>
        <translation>Abstand</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Polyline</source>
        <translation>Linienzug</translation>
    </message>
    <message>
        <location line="+10" />
        <source>(%1, %2, %3) m</source>
        <translation>(%1, %2, %3) m</translation>
    </message>
    <message>
        <location line="+5" />
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+8" />
        <source>%1 m (Δx %2, Δy %3, Δz %4 m)</source>
        <translation>%1 m (Δx %2, Δy %3, Δz %4 m)</translation>
    </message>
    <message numerus="yes">
        <location line="+4" />
        <source>%1 m (%n point(s))</source>
        <translation>
            <numerusform>%1 m (%n Punkt)</numerusform>
            <numerusform>%1 m (%n Punkte)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+41" />
        <source>Delete %n measurement(s)</source>
        <translation>
            <numerusform>%n Messung löschen</numerusform>
            <numerusform>%n Messungen löschen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+100" />
        <source>Double-click to rename</source>
        <translation>Doppelklick zum Umbenennen</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Value</source>
        <translation>Wert</translation>
    </message>
</context>
<context>
    <name>wl::gui::MeasurementsPanel</name>
    <message>
        <location filename="../app/gui/measurements_panel.cpp" line="+51" />
        <source>&amp;Delete</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&amp;Copy</source>
        <translation>&amp;Kopieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Characteristic lengths</source>
        <translation>Charakteristische Längen</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Delete the selected measurements (Delete)</source>
        <translation>Die gewählten Messungen löschen (Entf)</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Copy the selected measurements (all when none is selected) as text</source>
        <translation>Die gewählten Messungen (alle, wenn keine gewählt ist) als Text kopieren</translation>
    </message>
    <message>
        <location line="+13" />
        <source>Seed paper Sec. 5: L along the structure, W across it, D the height of its top over the waterline, measured above the waterline in the structure frame</source>
        <translation>Ausgangsartikel Abschn. 5: L entlang des Bauwerks, W quer dazu, D die Höhe seiner Oberkante über der Wasserlinie, gemessen über der Wasserlinie im Bauwerkssystem</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Reconstruction</source>
        <translation>Rekonstruktion</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Truth</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <location line="+2" />
        <source>L (m)</source>
        <translation>L (m)</translation>
    </message>
    <message>
        <location line="+0" />
        <source>W (m)</source>
        <translation>W (m)</translation>
    </message>
    <message>
        <location line="+0" />
        <source>D (m)</source>
        <translation>D (m)</translation>
    </message>
    <message>
        <location line="+93" />
        <source>Ratio error (mean of the L/W and L/D errors): %1 % against the truth, %2 % against its observed part. From %3.</source>
        <translation>Verhältnisfehler (Mittel der Fehler von L/W und L/D): %1 % gegenüber der Referenz, %2 % gegenüber ihrem beobachteten Teil. Aus %3.</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Cannot read %1: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The characteristic lengths are measured in the structure frame, against the ground truth: run waterline-cli evaluate %1 --truth MISSION_DIR (it writes metrics.json) and open the result again.</source>
        <translation>Die charakteristischen Längen werden im Bauwerkssystem gegen die Referenz gemessen: waterline-cli evaluate %1 --truth MISSION_DIR ausführen (es schreibt metrics.json) und das Ergebnis erneut öffnen.</translation>
    </message>
    <message>
        <location line="+11" />
        <source>Model extent in the map frame (axis-aligned box of the mesh): %1 x %2 x %3 m.</source>
        <translation>Modellausdehnung im Kartensystem (achsparalleler Quader des Netzes): %1 x %2 x %3 m.</translation>
    </message>
    <message>
        <location line="+14" />
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>wl::gui::PreferencesDialog</name>
    <message>
        <location filename="../app/gui/preferences_dialog.cpp" line="+16" />
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+6" />
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The language changes at the next start of Waterline (waterline --lang CODE overrides it for one run).</source>
        <translation>Die Sprache wechselt beim nächsten Start von Waterline (waterline --lang CODE setzt sie für einen Lauf).</translation>
    </message>
</context>
<context>
    <name>wl::gui::ProjectDocument</name>
    <message>
        <location filename="../app/gui/project_document.cpp" line="+91" />
        <source>Change point size</source>
        <translation>Punktgröße ändern</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Change colouring</source>
        <translation>Färbung ändern</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Change colour map</source>
        <translation>Farbskala ändern</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Show all scans</source>
        <translation>Alle Scans zeigen</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Show current scan</source>
        <translation>Aktuellen Scan zeigen</translation>
    </message>
</context>
<context>
    <name>wl::gui::ProjectSession</name>
    <message>
        <location filename="../app/gui/project_session.cpp" line="+70" />
        <source>&amp;New Project from Mission or Scan Folder...</source>
        <translation>&amp;Neues Projekt aus Mission oder Scan-Ordner ...</translation>
    </message>
    <message>
        <location line="+4" />
        <source>&amp;Open Project...</source>
        <translation>Projekt &amp;öffnen ...</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+5" />
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Save Project &amp;As...</source>
        <translation>Projekt speichern &amp;unter ...</translation>
    </message>
    <message>
        <location line="+19" />
        <source>%1 (unsaved project)</source>
        <translation>%1 (ungespeichertes Projekt)</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Waterline[*]</source>
        <translation>Waterline[*]</translation>
    </message>
    <message>
        <location line="+0" />
        <source>%1[*] - Waterline</source>
        <translation>%1[*] – Waterline</translation>
    </message>
    <message>
        <location line="+24" />
        <source>nothing to save: open a mission or scan folder first</source>
        <translation>nichts zu speichern: zuerst eine Mission oder einen Scan-Ordner öffnen</translation>
    </message>
    <message>
        <location line="+17" />
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+9" />
        <location line="+16" />
        <source>Cannot save</source>
        <translation>Speichern nicht möglich</translation>
    </message>
    <message>
        <location line="-16" />
        <location line="+16" />
        <source>Cannot save %1:
%2</source>
        <translation>%1 kann nicht gespeichert werden:
%2</translation>
    </message>
    <message>
        <location line="-7" />
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <location line="+1" />
        <location line="+80" />
        <source>Waterline projects (*.wlproj)</source>
        <translation>Waterline-Projekte (*.wlproj)</translation>
    </message>
    <message>
        <location line="-68" />
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>The project has unsaved changes. Save them?</source>
        <translation>Das Projekt hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <location line="+36" />
        <source>Cannot open %1</source>
        <translation>%1 kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+6" />
        <source>%1 is a version %2 project: it will be saved as version %3</source>
        <translation>%1 ist ein Projekt der Version %2: es wird als Version %3 gespeichert</translation>
    </message>
    <message>
        <location line="+14" />
        <source>New Project from Mission or Scan Folder</source>
        <translation>Neues Projekt aus Mission oder Scan-Ordner</translation>
    </message>
    <message>
        <location line="+4" />
        <location line="+12" />
        <location line="+7" />
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <location line="-19" />
        <location line="+12" />
        <location line="+7" />
        <source>Cannot open %1:
%2</source>
        <translation>%1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <location line="-13" />
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location line="+41" />
        <source>(no recent projects)</source>
        <translation>(keine zuletzt geöffneten Projekte)</translation>
    </message>
    <message>
        <location line="+4" />
        <source>&amp;Clear List</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <location line="+24" />
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+36" />
        <source>Restore autosaved project?</source>
        <translation>Automatisch gespeichertes Projekt wiederherstellen?</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Waterline did not exit cleanly last time. Restore the autosaved state of %1?</source>
        <translation>Waterline wurde beim letzten Mal nicht sauber beendet. Den automatisch gespeicherten Stand von %1 wiederherstellen?</translation>
    </message>
    <message>
        <location line="+2" />
        <source>the unsaved project</source>
        <translation>dem ungespeicherten Projekt</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Restore</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <location line="+18" />
        <source>Cannot restore</source>
        <translation>Wiederherstellen nicht möglich</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cannot restore the autosave:
%1</source>
        <translation>Die automatische Sicherung kann nicht wiederhergestellt werden:
%1</translation>
    </message>
</context>
<context>
    <name>wl::gui::ReconstructPanel</name>
    <message>
        <location filename="../app/gui/reconstruct_panel.cpp" line="+30" />
        <source>&amp;Reconstruct</source>
        <translation>&amp;Rekonstruieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Reconstruct</source>
        <translation>Rekonstruieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Auto-update</source>
        <translation>Automatisch aktualisieren</translation>
    </message>
    <message>
        <location line="+8" />
        <source>Run the reconstruction with these parameters in the background (only the stages a changed parameter made stale run again)</source>
        <translation>Die Rekonstruktion mit diesen Parametern im Hintergrund ausführen (nur die Stufen, die ein geänderter Parameter veralten ließ, laufen erneut)</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Stop the running reconstruction (within a second)</source>
        <translation>Die laufende Rekonstruktion anhalten (binnen einer Sekunde)</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Open a mission, set the parameters and press Reconstruct.</source>
        <translation>Eine Mission öffnen, die Parameter setzen und Rekonstruieren drücken.</translation>
    </message>
    <message>
        <location line="+4" />
        <source>After an edit that leaves only the occupancy export and the mesh stale, reconstruct by itself (seconds; never ICP or the fusion)</source>
        <translation>Nach einer Änderung, die nur den Belegungsexport und das Netz veralten lässt, selbst rekonstruieren (Sekunden; nie ICP oder die Fusion)</translation>
    </message>
    <message>
        <location line="+47" />
        <source>Reconstruction done: %1</source>
        <translation>Rekonstruktion fertig: %1</translation>
    </message>
    <message>
        <location line="+5" />
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Reconstruction failed: %1</source>
        <translation>Rekonstruktion fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Reconstruction cancelled</source>
        <translation>Rekonstruktion abgebrochen</translation>
    </message>
    <message>
        <location line="+35" />
        <source>Auto-update waits: %1 must run again; press Reconstruct.</source>
        <translation>Automatisches Aktualisieren wartet: %1 muss neu laufen; Rekonstruieren drücken.</translation>
    </message>
    <message>
        <location line="+22" />
        <source>Starting...</source>
        <translation>Wird gestartet ...</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Cancelling...</source>
        <translation>Wird abgebrochen ...</translation>
    </message>
    <message>
        <location line="+14" />
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Reconstructing: %1</source>
        <translation>Rekonstruktion läuft: %1</translation>
    </message>
</context>
<context>
    <name>wl::gui::ReconstructionLayers</name>
    <message>
        <location filename="../app/gui/reconstruction_layers.cpp" line="+17" />
        <source>Merged map</source>
        <translation>Zusammengeführte Karte</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Dense cloud</source>
        <translation>Dichte Wolke</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Occupancy</source>
        <translation>Belegung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar (tuning)</source>
        <translation>Sonar (Abstimmung)</translation>
    </message>
    <message>
        <location line="+96" />
        <location line="+4" />
        <source>%L1 points</source>
        <translation>%L1 Punkte</translation>
    </message>
    <message>
        <location line="-1" />
        <source>%L1 of %L2 points</source>
        <translation>%L1 von %L2 Punkten</translation>
    </message>
    <message>
        <location line="+4" />
        <source>%L1 poses, %L2 rejected</source>
        <translation>%L1 Posen, %L2 verworfen</translation>
    </message>
    <message>
        <location line="+3" />
        <source>%L1 poses, %L2 rejected, track lost %L3 time(s)</source>
        <translation>%L1 Posen, %L2 verworfen, Spur %L3-mal verloren</translation>
    </message>
    <message>
        <location line="+5" />
        <source>%L1 of %L2 voxels</source>
        <translation>%L1 von %L2 Voxeln</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%L1 faces</source>
        <translation>%L1 Dreiecke</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%L1 detections</source>
        <translation>%L1 Detektionen</translation>
    </message>
</context>
<context>
    <name>wl::gui::ReportExport</name>
    <message>
        <location filename="../app/gui/report_export.cpp" line="+48" />
        <source>Export &amp;Report...</source>
        <translation>&amp;Bericht exportieren ...</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Write the PDF inspection report of the result shown</source>
        <translation>Den PDF-Inspektionsbericht des angezeigten Ergebnisses schreiben</translation>
    </message>
    <message>
        <location line="+32" />
        <source>No reconstruction result is shown.</source>
        <translation>Es wird kein Rekonstruktionsergebnis angezeigt.</translation>
    </message>
    <message>
        <location line="+0" />
        <source>A report is being written.</source>
        <translation>Ein Bericht wird geschrieben.</translation>
    </message>
    <message>
        <location line="+19" />
        <source>Reading the result...</source>
        <translation>Das Ergebnis wird gelesen...</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Writing the report %1...</source>
        <translation>Der Bericht %1 wird geschrieben...</translation>
    </message>
    <message>
        <location line="+31" />
        <source>Rendering the model views...</source>
        <translation>Die Modellansichten werden gerendert...</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Rendering the model views (%1 of %2)...</source>
        <translation>Die Modellansichten werden gerendert (%1 von %2)...</translation>
    </message>
    <message>
        <location line="+11" />
        <location line="+10" />
        <source>Writing the pages...</source>
        <translation>Die Seiten werden geschrieben...</translation>
    </message>
    <message numerus="yes">
        <location line="+4" />
        <source>Report written: %1 (%n page(s))</source>
        <translation>
            <numerusform>Bericht geschrieben: %1 (%n Seite)</numerusform>
            <numerusform>Bericht geschrieben: %1 (%n Seiten)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1" />
        <source>; no model views: %1</source>
        <translation>; ohne Modellansichten: %1</translation>
    </message>
    <message>
        <location line="-72" />
        <location line="+129" />
        <source>Export Report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <location line="-36" />
        <source>Cancelling...</source>
        <translation>Wird abgebrochen ...</translation>
    </message>
    <message>
        <location line="+14" />
        <source>Report cancelled: %1 was not written</source>
        <translation>Bericht abgebrochen: %1 wurde nicht geschrieben</translation>
    </message>
    <message>
        <location line="+23" />
        <source>PDF files (*.pdf)</source>
        <translation>PDF-Dateien (*.pdf)</translation>
    </message>
    <message>
        <location line="-18" />
        <source>Cannot export the report</source>
        <translation>Bericht kann nicht exportiert werden</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cannot write %1:
%2</source>
        <translation>%1 kann nicht geschrieben werden:
%2</translation>
    </message>
</context>
<context>
    <name>wl::gui::ResultExportMenu</name>
    <message>
        <location filename="../app/gui/result_export_menu.cpp" line="+39" />
        <source>PLY mesh (*.ply)</source>
        <translation>PLY-Netz (*.ply)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>OBJ mesh with materials (*.obj)</source>
        <translation>OBJ-Netz mit Materialien (*.obj)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>STL mesh, binary (*.stl)</source>
        <translation>STL-Netz, binär (*.stl)</translation>
    </message>
    <message>
        <location line="+2" />
        <source>OctoMap tree (*.bt)</source>
        <translation>OctoMap-Baum (*.bt)</translation>
    </message>
    <message>
        <location line="+2" />
        <source>TUM trajectory (*.tum)</source>
        <translation>TUM-Trajektorie (*.tum)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>CSV trajectory (*.csv)</source>
        <translation>CSV-Trajektorie (*.csv)</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Dense cloud, PLY (*.ply)</source>
        <translation>Dichte Punktwolke, PLY (*.ply)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Dense cloud, PCD (*.pcd)</source>
        <translation>Dichte Punktwolke, PCD (*.pcd)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Dense cloud, LAS 1.4 (*.las)</source>
        <translation>Dichte Punktwolke, LAS 1.4 (*.las)</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Map cloud, PLY (*.ply)</source>
        <translation>Kartenwolke, PLY (*.ply)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Map cloud, PCD (*.pcd)</source>
        <translation>Kartenwolke, PCD (*.pcd)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Map cloud, LAS 1.4 (*.las)</source>
        <translation>Kartenwolke, LAS 1.4 (*.las)</translation>
    </message>
    <message>
        <location line="+8" />
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <location line="+10" />
        <source>&amp;Mesh...</source>
        <translation>&amp;Netz...</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&amp;Cloud...</source>
        <translation>&amp;Punktwolke...</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&amp;Occupancy Grid...</source>
        <translation>&amp;Belegungsgitter...</translation>
    </message>
    <message>
        <location line="+1" />
        <source>&amp;Trajectory...</source>
        <translation>&amp;Trajektorie...</translation>
    </message>
    <message>
        <location line="+2" />
        <source>&amp;Screenshot of the View...</source>
        <translation>&amp;Bildschirmfoto der Ansicht...</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Save the 3-D view as a PNG at a size you choose</source>
        <translation>Die 3-D-Ansicht als PNG in einer wählbaren Größe speichern</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Screenshot saved: %1</source>
        <translation>Bildschirmfoto gespeichert: %1</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Cancel Export</source>
        <translation>Export abbrechen</translation>
    </message>
    <message>
        <location line="+26" />
        <location line="+50" />
        <source>No reconstruction result is shown.</source>
        <translation>Es wird kein Rekonstruktionsergebnis angezeigt.</translation>
    </message>
    <message>
        <location line="-48" />
        <location line="+48" />
        <source>An export is running.</source>
        <translation>Ein Export läuft.</translation>
    </message>
    <message>
        <location line="-43" />
        <source>Export the mesh as PLY, OBJ (with MTL) or STL</source>
        <translation>Das Netz als PLY, OBJ (mit MTL) oder STL exportieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>This result has no mesh (mesh.ply): reconstruct with a mesher.</source>
        <translation>Dieses Ergebnis hat kein Netz (mesh.ply): mit einem Vernetzer rekonstruieren.</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Export the dense or the map cloud as PLY, PCD or LAS</source>
        <translation>Die dichte Punktwolke oder die Kartenwolke als PLY, PCD oder LAS exportieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>This result has no cloud (dense.ply or map.ply).</source>
        <translation>Dieses Ergebnis hat keine Punktwolke (dense.ply oder map.ply).</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Export the occupancy grid as an OctoMap tree (.bt)</source>
        <translation>Das Belegungsgitter als OctoMap-Baum (.bt) exportieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>This result has no occupancy grid (occupancy.bt): reconstruct in offline mode.</source>
        <translation>Dieses Ergebnis hat kein Belegungsgitter (occupancy.bt): im Offline-Modus rekonstruieren.</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Export the trajectory as TUM or CSV</source>
        <translation>Die Trajektorie als TUM oder CSV exportieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>This result has no trajectory (trajectory.tum).</source>
        <translation>Dieses Ergebnis hat keine Trajektorie (trajectory.tum).</translation>
    </message>
    <message>
        <location line="+17" />
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="+36" />
        <source>Exporting: %1</source>
        <translation>Export: %1</translation>
    </message>
    <message>
        <location line="+10" />
        <source>Exported %1 (%2 %3) and %4</source>
        <translation>Exportiert: %1 (%2 %3) und %4</translation>
    </message>
    <message>
        <location line="+16" />
        <source>Exporting %1...</source>
        <translation>Exportiere %1...</translation>
    </message>
    <message>
        <location line="+22" />
        <source>Export cancelled: %1 was not written</source>
        <translation>Export abgebrochen: %1 wurde nicht geschrieben</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cannot write %1:
%2</source>
        <translation>%1 kann nicht geschrieben werden:
%2</translation>
    </message>
</context>
<context>
    <name>wl::gui::ScanPanel</name>
    <message>
        <location filename="../app/gui/scan_panel.cpp" line="+20" />
        <source>Scan</source>
        <translation>Scan</translation>
    </message>
    <message>
        <location line="+9" />
        <source>Scan shown in the view (Page Up / Page Down step through scans)</source>
        <translation>In der Ansicht gezeigter Scan (Bild auf / Bild ab blättern durch die Scans)</translation>
    </message>
    <message>
        <location line="+20" />
        <source>of %1</source>
        <translation>von %1</translation>
    </message>
    <message>
        <location line="+9" />
        <source>t = %1 s  %2</source>
        <translation>t = %1 s  %2</translation>
    </message>
</context>
<context>
    <name>wl::gui::StageStatus</name>
    <message>
        <location filename="../app/gui/stage_status.cpp" line="+186" />
        <source>Not run yet</source>
        <translation>Noch nicht gelaufen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Reconstruct runs this stage: this result folder has no result of it</source>
        <translation>Rekonstruieren führt diese Stufe aus: dieser Ergebnisordner hat kein Ergebnis von ihr</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Up to date</source>
        <translation>Aktuell</translation>
    </message>
    <message>
        <location line="+2" />
        <source>The result in the folder was made with these parameters; Reconstruct re-uses it</source>
        <translation>Das Ergebnis im Ordner wurde mit diesen Parametern erzeugt; Rekonstruieren verwendet es wieder</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Stale</source>
        <translation>Veraltet</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Stale: %1 changed</source>
        <translation>Veraltet: %1 geändert</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Reconstruct runs this stage again (a parameter of it or of a stage before it changed)</source>
        <translation>Rekonstruieren führt diese Stufe erneut aus (ein Parameter von ihr oder einer Stufe davor hat sich geändert)</translation>
    </message>
    <message>
        <location line="+7" />
        <source>Changed, in the cache</source>
        <translation>Geändert, im Zwischenspeicher</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Changed: %1 (in the cache)</source>
        <translation>Geändert: %1 (im Zwischenspeicher)</translation>
    </message>
    <message>
        <location line="+2" />
        <source>The result shown was made with other parameters; the cache holds this stage's result for these, so Reconstruct only re-uses it</source>
        <translation>Das angezeigte Ergebnis wurde mit anderen Parametern erzeugt; der Zwischenspeicher hält das Ergebnis dieser Stufe für diese, Rekonstruieren verwendet es also nur wieder</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Running...</source>
        <translation>Läuft...</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Not part of this run</source>
        <translation>Nicht Teil dieses Laufs</translation>
    </message>
    <message>
        <location line="+2" />
        <source>The run skips this stage in this mode or with these parameters (sonar: combined mode only; mesh: not with mesher none)</source>
        <translation>Der Lauf überspringt diese Stufe in diesem Modus oder mit diesen Parametern (Sonar: nur im kombinierten Modus; Netz: nicht mit Vernetzer none)</translation>
    </message>
</context>
<context>
    <name>wl::gui::ViewScreenshotDialog</name>
    <message>
        <location filename="../app/gui/view_screenshot.cpp" line="+26" />
        <source>Screenshot of the View</source>
        <translation>Bildschirmfoto der Ansicht</translation>
    </message>
    <message>
        <location line="+6" />
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Width:</source>
        <translation>Breite:</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Height:</source>
        <translation>Höhe:</translation>
    </message>
    <message>
        <location line="+11" />
        <source>the view gave an empty picture</source>
        <translation>die Ansicht lieferte ein leeres Bild</translation>
    </message>
    <message>
        <location line="+3" />
        <source>the PNG could not be encoded</source>
        <translation>das PNG konnte nicht kodiert werden</translation>
    </message>
    <message>
        <location line="+15" />
        <source>Save Screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <location line="+2" />
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <location line="+6" />
        <source>Cannot save the screenshot</source>
        <translation>Bildschirmfoto kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cannot write %1:
%2</source>
        <translation>%1 kann nicht geschrieben werden:
%2</translation>
    </message>
</context>
<context>
    <name>wl::params</name>
    <message>
        <location filename="../widgets/parameter_texts.cpp" line="+14" />
        <source>Registration</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Refinement</source>
        <translation>Verfeinerung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar</source>
        <translation>Sonar</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Dense cloud</source>
        <translation>Dichte Punktwolke</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Occupancy fusion</source>
        <translation>Belegungsfusion</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Occupancy export</source>
        <translation>Belegungsexport</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <location line="+1" />
        <source>General</source>
        <translation>Allgemein</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Rejection</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Merged map</source>
        <translation>Zusammengeführte Karte</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Tracking</source>
        <translation>Verfolgung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Occupancy</source>
        <translation>Belegung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Execution</source>
        <translation>Ausführung</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Given trajectory file</source>
        <translation>Vorgegebene Trajektoriendatei</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cell size</source>
        <translation>Zellgröße</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Scan interval Δt</source>
        <translation>Scanabstand Δt</translation>
    </message>
    <message>
        <location line="+1" />
        <source>ICP iterations</source>
        <translation>ICP-Iterationen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>ICP metric</source>
        <translation>ICP-Metrik</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Robust kernel</source>
        <translation>Robuster Kern</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Robust kernel scale</source>
        <translation>Skala des robusten Kerns</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Convergence: translation</source>
        <translation>Konvergenz: Verschiebung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Convergence: rotation</source>
        <translation>Konvergenz: Drehung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Maximum speed</source>
        <translation>Höchstgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Maximum acceleration</source>
        <translation>Höchstbeschleunigung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Coarse cell size</source>
        <translation>Grobe Zellgröße</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Coarse map cell size</source>
        <translation>Grobe Kartenzellgröße</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Coarse correspondence distance</source>
        <translation>Grobe Korrespondenzdistanz</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Coarse iterations</source>
        <translation>Grobe Iterationen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Coarse ICP metric</source>
        <translation>Grobe ICP-Metrik</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Coarse position prior σ</source>
        <translation>Grobe Positions-Vorinformation σ</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Attitude search: roll and pitch</source>
        <translation>Lagesuche: Rollen und Nicken</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Attitude search: yaw</source>
        <translation>Lagesuche: Gieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Attitude search: step</source>
        <translation>Lagesuche: Schrittweite</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Attitude search: radius</source>
        <translation>Lagesuche: Radius</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Point-to-point fallback</source>
        <translation>Punkt-zu-Punkt-Rückfall</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Bootstrap period</source>
        <translation>Anlaufzeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Predict rotation</source>
        <translation>Drehung vorhersagen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Predict heave</source>
        <translation>Hub vorhersagen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Heave span</source>
        <translation>Hubspanne</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Correspondence margin</source>
        <translation>Korrespondenzzuschlag</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Fine correspondence distance</source>
        <translation>Feine Korrespondenzdistanz</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Fine along-track hypothesis</source>
        <translation>Feine Hypothese längs der Fahrt</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Fine position prior share</source>
        <translation>Feiner Anteil der Positions-Vorinformation</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Constant-velocity guess</source>
        <translation>Schätzung mit konstanter Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>LiDAR minimum range</source>
        <translation>LiDAR-Mindestentfernung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>LiDAR maximum range</source>
        <translation>LiDAR-Höchstentfernung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Minimum points per scan</source>
        <translation>Mindestpunkte je Scan</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Maximum residual ratio</source>
        <translation>Höchstes Residuenverhältnis</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Minimum goodness</source>
        <translation>Mindestgüte</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Minimum overlap share</source>
        <translation>Mindestanteil der Überlappung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Beyond-bound overlap gain</source>
        <translation>Überlappungsgewinn jenseits der Schranke</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Maximum jump</source>
        <translation>Größter Sprung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Maximum rotation</source>
        <translation>Größte Drehung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Map voxel size</source>
        <translation>Kartenvoxelgröße</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Points per map voxel</source>
        <translation>Punkte je Kartenvoxel</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Map radius</source>
        <translation>Kartenradius</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Adaptive tracking</source>
        <translation>Adaptive Verfolgung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Tracking rotation budget</source>
        <translation>Drehbudget der Verfolgung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Relocalise after failures</source>
        <translation>Neu lokalisieren nach Fehlschlägen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>New segment after</source>
        <translation>Neues Segment nach</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Minimum tracked share</source>
        <translation>Mindestanteil verfolgt</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Refine trajectory</source>
        <translation>Trajektorie verfeinern</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Refinement method</source>
        <translation>Verfeinerungsmethode</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Refinement position prior σ</source>
        <translation>Positions-Vorinformation σ der Verfeinerung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Loop closure radius</source>
        <translation>Radius der Schleifenschlüsse</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Loop closures per scan</source>
        <translation>Schleifenschlüsse je Scan</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Dense cloud maximum range</source>
        <translation>Höchstentfernung der dichten Punktwolke</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Voxel size</source>
        <translation>Voxelgröße</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Maximum ray length</source>
        <translation>Größte Strahllänge</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Hit probability</source>
        <translation>Trefferwahrscheinlichkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Miss probability</source>
        <translation>Fehlwahrscheinlichkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Grazing clearance</source>
        <translation>Streifabstand</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Grazing angle</source>
        <translation>Streifwinkel</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Lower clamping probability</source>
        <translation>Untere Begrenzungswahrscheinlichkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Upper clamping probability</source>
        <translation>Obere Begrenzungswahrscheinlichkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Occupancy threshold</source>
        <translation>Belegungsschwelle</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Mesher</source>
        <translation>Vernetzer</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Mesher input</source>
        <translation>Eingabe des Vernetzers</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Minimum cluster size</source>
        <translation>Kleinste Clustergröße</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Cluster reach</source>
        <translation>Clusterreichweite</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Normal neighbours</source>
        <translation>Nachbarn der Normalen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Ball-pivoting radii</source>
        <translation>Ball-Pivoting-Radien</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Poisson depth</source>
        <translation>Poisson-Tiefe</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Poisson point weight</source>
        <translation>Poisson-Punktgewicht</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Poisson trim distance</source>
        <translation>Poisson-Beschnittabstand</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Poisson density trim</source>
        <translation>Poisson-Dichtebeschnitt</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar-to-LiDAR translation</source>
        <translation>Sonar-zu-LiDAR-Verschiebung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar-to-LiDAR roll, pitch, yaw</source>
        <translation>Sonar-zu-LiDAR Rollen, Nicken, Gieren</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Echo detector</source>
        <translation>Echodetektor</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Background clusters</source>
        <translation>Hintergrundcluster</translation>
    </message>
    <message>
        <location line="+1" />
        <source>CFAR false-alarm rate</source>
        <translation>CFAR-Falschalarmrate</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Edge false-alarm rate</source>
        <translation>Kanten-Falschalarmrate</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Support beams</source>
        <translation>Stützstrahlen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Support range bins</source>
        <translation>Stütz-Entfernungszellen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Supporting beams required</source>
        <translation>Nötige stützende Strahlen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar minimum range</source>
        <translation>Sonar-Mindestentfernung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Ring-down factor</source>
        <translation>Ausschwingfaktor</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Speed of sound</source>
        <translation>Schallgeschwindigkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar clock offset</source>
        <translation>Sonar-Uhrversatz</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Ping pose</source>
        <translation>Ping-Pose</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Maximum pose gap</source>
        <translation>Größte Posenlücke</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar depth</source>
        <translation>Sonartiefe</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Surface margin</source>
        <translation>Oberflächenzuschlag</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar hit probability</source>
        <translation>Sonar-Trefferwahrscheinlichkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Sonar miss probability</source>
        <translation>Sonar-Fehlwahrscheinlichkeit</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Update interval: distance</source>
        <translation>Aktualisierungsabstand: Weg</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Update interval: turn</source>
        <translation>Aktualisierungsabstand: Drehung</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Elevation aperture</source>
        <translation>Öffnungswinkel in der Elevation</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Worker threads</source>
        <translation>Arbeitsthreads</translation>
    </message>
</context>
<context>
    <name>wl::widgets::CloudLayer</name>
    <message>
        <location filename="../widgets/cloud_layer.cpp" line="+252" />
        <source>height [m]</source>
        <translation>Höhe [m]</translation>
    </message>
    <message>
        <location line="+1" />
        <source>intensity</source>
        <translation>Intensität</translation>
    </message>
</context>
<context>
    <name>wl::widgets::LayerList</name>
    <message>
        <location filename="../widgets/layer_list.cpp" line="+15" />
        <source>Check a layer to show it in the 3-D view, uncheck it to hide it</source>
        <translation>Eine Ebene anhaken, um sie in der 3-D-Ansicht zu zeigen, abhaken, um sie zu verbergen</translation>
    </message>
    <message>
        <location line="+28" />
        <source>(removed)</source>
        <translation>(entfernt)</translation>
    </message>
    <message>
        <location line="+31" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+4" />
        <source>Show or hide %1</source>
        <translation>%1 zeigen oder verbergen</translation>
    </message>
    <message>
        <location line="+1" />
        <source>%1: not in this result</source>
        <translation>%1: nicht in diesem Ergebnis</translation>
    </message>
</context>
<context>
    <name>wl::widgets::OccupancyLayer</name>
    <message>
        <location filename="../widgets/occupancy_layer.cpp" line="+55" />
        <source>P(occupied)</source>
        <translation>P(belegt)</translation>
    </message>
</context>
<context>
    <name>wl::widgets::ParameterPanel</name>
    <message>
        <location filename="../widgets/parameter_panel.cpp" line="+127" />
        <source>default</source>
        <translation>Standard</translation>
    </message>
    <message>
        <location line="+70" />
        <source>Find a parameter (name, key or help)</source>
        <translation>Parameter suchen (Name, Schlüssel oder Hilfe)</translation>
    </message>
    <message>
        <location line="+3" />
        <source>Shows the parameters whose name, key or help text holds every word typed; Advanced parts open to show their matches</source>
        <translation>Zeigt die Parameter, deren Name, Schlüssel oder Hilfetext jedes eingegebene Wort enthält; Erweitert-Bereiche öffnen sich für ihre Treffer</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Reset all</source>
        <translation>Alle zurücksetzen</translation>
    </message>
    <message>
        <location line="+2" />
        <source>Every changed parameter back to its default (one undo step)</source>
        <translation>Jeden geänderten Parameter auf seinen Standardwert zurücksetzen (ein Rückgängig-Schritt)</translation>
    </message>
    <message>
        <location line="+62" />
        <source>Back to the default, %1</source>
        <translation>Zurück zum Standardwert, %1</translation>
    </message>
    <message>
        <location line="+31" />
        <source>Show or hide the expert parameters of this stage</source>
        <translation>Die Expertenparameter dieser Stufe zeigen oder verbergen</translation>
    </message>
    <message>
        <location line="+139" />
        <source>Reset all parameters</source>
        <translation>Alle Parameter zurücksetzen</translation>
    </message>
    <message>
        <location line="+19" />
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <location line="+0" />
        <source>Reset %1</source>
        <translation>%1 zurücksetzen</translation>
    </message>
    <message>
        <location line="+53" />
        <source>Advanced (%1 of %2)</source>
        <translation>Erweitert (%1 von %2)</translation>
    </message>
    <message>
        <location line="+1" />
        <source>Advanced (%1)</source>
        <translation>Erweitert (%1)</translation>
    </message>
    <message>
        <location line="-126" />
        <source>comma-separated values</source>
        <translation>durch Kommas getrennte Werte</translation>
    </message>
</context>
</TS>