<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>FootDefinitions</name>
    <message>
        <source>Foot length</source>
        <translation>Longueur du pied</translation>
    </message>
    <message>
        <source>From the pternion (rearmost heel point, P4) to the tip of the longest toe, parallel to the foot axis (P4 to the tip of the second toe, P3); standing, weight on both feet.</source>
        <translation>Du pternion (point le plus postérieur du talon, P4) à l&apos;extrémité de l&apos;orteil le plus long, parallèlement à l&apos;axe du pied (de P4 à l&apos;extrémité du deuxième orteil, P3) ; debout, poids sur les deux pieds.</translation>
    </message>
    <message>
        <source>Foot width</source>
        <translation>Largeur du pied</translation>
    </message>
    <message>
        <source>Distance across the foot axis between the metatarsale tibiale (P1, 1st metatarsal head) and the metatarsale fibulare (P2, 5th metatarsal head).</source>
        <translation>Distance, perpendiculairement à l&apos;axe du pied, entre le métatarsien tibial (P1, tête du 1er métatarsien) et le métatarsien fibulaire (P2, tête du 5e métatarsien).</translation>
    </message>
    <message>
        <source>Ball girth</source>
        <translation>Tour de métatarse</translation>
    </message>
    <message>
        <source>Tape round the foot over the metatarsale tibiale (P1) and fibulare (P2), in the plane through P1, P2 and the dorsal point P5; the tape bridges the arch (convex hull of the section).</source>
        <translation>Ruban autour du pied passant par le métatarsien tibial (P1) et fibulaire (P2), dans le plan de P1, P2 et du point dorsal P5 ; le ruban enjambe la voûte (enveloppe convexe de la section).</translation>
    </message>
    <message>
        <source>Instep girth</source>
        <translation>Tour de cou-de-pied</translation>
    </message>
    <message>
        <source>Shortest tape through the instep point (P6, dorsal prominence of the middle cuneiform) and round the sole, across the foot axis (convex hull of the section).</source>
        <translation>Ruban le plus court passant par le point du cou-de-pied (P6, saillie dorsale du cunéiforme intermédiaire) et autour de la plante, en travers de l&apos;axe du pied (enveloppe convexe de la section).</translation>
    </message>
    <message>
        <source>Short heel girth</source>
        <translation>Tour de talon court</translation>
    </message>
    <message>
        <source>Tape round the back of the heel (P4) and over the ankle-instep junction (P8), in the plane through P4 and P8 across the foot axis.</source>
        <translation>Ruban autour de l&apos;arrière du talon (P4) et par la jonction cheville-cou-de-pied (P8), dans le plan de P4 et P8 perpendiculaire à l&apos;axe du pied.</translation>
    </message>
    <message>
        <source>Height of metatarsus</source>
        <translation>Hauteur du métatarse</translation>
    </message>
    <message>
        <source>Height above the platform of the dorsal point over the metatarsal heads (P5).</source>
        <translation>Hauteur au-dessus de la plate-forme du point dorsal situé au-dessus des têtes métatarsiennes (P5).</translation>
    </message>
    <message>
        <source>Height of tarsus</source>
        <translation>Hauteur du tarse</translation>
    </message>
    <message>
        <source>Height above the platform of the instep point (P6).</source>
        <translation>Hauteur au-dessus de la plate-forme du point du cou-de-pied (P6).</translation>
    </message>
    <message>
        <source>Height of talus</source>
        <translation>Hauteur du talus</translation>
    </message>
    <message>
        <source>Height above the platform of the highest point of the talus region (P7).</source>
        <translation>Hauteur au-dessus de la plate-forme du point le plus haut de la région du talus (P7).</translation>
    </message>
    <message>
        <source>Metatarsale tibiale</source>
        <translation>Métatarsien tibial</translation>
    </message>
    <message>
        <source>Most medial prominence of the 1st metatarsal head.</source>
        <translation>Saillie la plus médiale de la tête du 1er métatarsien.</translation>
    </message>
    <message>
        <source>Metatarsale fibulare</source>
        <translation>Métatarsien fibulaire</translation>
    </message>
    <message>
        <source>Most lateral prominence of the 5th metatarsal head.</source>
        <translation>Saillie la plus latérale de la tête du 5e métatarsien.</translation>
    </message>
    <message>
        <source>Tip of the second toe</source>
        <translation>Extrémité du deuxième orteil</translation>
    </message>
    <message>
        <source>Front end of the foot axis.</source>
        <translation>Extrémité avant de l&apos;axe du pied.</translation>
    </message>
    <message>
        <source>Pternion</source>
        <translation>Pternion</translation>
    </message>
    <message>
        <source>Rearmost point of the heel; rear end of the foot axis.</source>
        <translation>Point le plus postérieur du talon ; extrémité arrière de l&apos;axe du pied.</translation>
    </message>
    <message>
        <source>Metatarsus point</source>
        <translation>Point du métatarse</translation>
    </message>
    <message>
        <source>Dorsal point over the metatarsal heads (height H1).</source>
        <translation>Point dorsal au-dessus des têtes métatarsiennes (hauteur H1).</translation>
    </message>
    <message>
        <source>Instep point</source>
        <translation>Point du cou-de-pied</translation>
    </message>
    <message>
        <source>Dorsal prominence of the middle cuneiform (height H2, instep girth).</source>
        <translation>Saillie dorsale du cunéiforme intermédiaire (hauteur H2, tour de cou-de-pied).</translation>
    </message>
    <message>
        <source>Talus point</source>
        <translation>Point du talus</translation>
    </message>
    <message>
        <source>Highest point of the talus region (height H3).</source>
        <translation>Point le plus haut de la région du talus (hauteur H3).</translation>
    </message>
    <message>
        <source>Ankle-instep junction</source>
        <translation>Jonction cheville-cou-de-pied</translation>
    </message>
    <message>
        <source>Where the instep meets the front of the leg (short heel girth).</source>
        <translation>Là où le cou-de-pied rejoint l&apos;avant de la jambe (tour de talon court).</translation>
    </message>
    <message>
        <source>Tip of the longest toe</source>
        <translation>Extrémité de l&apos;orteil le plus long</translation>
    </message>
    <message>
        <source>Front end of the foot length.</source>
        <translation>Extrémité avant de la longueur du pied.</translation>
    </message>
</context>
<context>
    <name>Measurement</name>
    <message numerus="yes">
        <source> (%n warning(s))</source>
        <translation>
            <numerusform> (%n avertissement)</numerusform>
            <numerusform> (%n avertissements)</numerusform>
        </translation>
    </message>
    <message>
        <source>Unknown landmark &apos;%1&apos;; known landmarks: %2.</source>
        <translation>Repère « %1 » inconnu ; repères connus : %2.</translation>
    </message>
    <message>
        <source>Unknown measurement &apos;%1&apos;; known measurements: %2.</source>
        <translation>Mesure « %1 » inconnue ; mesures connues : %2.</translation>
    </message>
    <message>
        <source>Landmarks: P3 (second toe tip) and P4 (pternion) are on one vertical line, so they define no foot axis. Move one of them along the foot.</source>
        <translation>Repères : P3 (extrémité du deuxième orteil) et P4 (pternion) sont sur une même verticale et ne définissent donc pas d&apos;axe du pied. Déplacez l&apos;un d&apos;eux le long du pied.</translation>
    </message>
    <message>
        <source>Landmark %1: the new position is not a finite point. Place it on the mesh.</source>
        <translation>Repère %1 : la nouvelle position n&apos;est pas un point fini. Placez-le sur le maillage.</translation>
    </message>
    <message>
        <source>landmarks.json: &apos;%1&apos; is not an array [x, y, z] of numbers (mm). Fix or remove the file to start from the detected landmarks.</source>
        <translation>landmarks.json : « %1 » n&apos;est pas un tableau [x, y, z] de nombres (mm). Corrigez ou supprimez le fichier pour repartir des repères détectés.</translation>
    </message>
    <message>
        <source>measurements.json: override &apos;%1&apos; is not a positive number of mm. Fix or remove it.</source>
        <translation>measurements.json : la valeur saisie « %1 » n&apos;est pas un nombre positif de mm. Corrigez-la ou supprimez-la.</translation>
    </message>
</context>
<context>
    <name>RigCalibration</name>
    <message>
        <source>Last calibration (%1) %2: %3</source>
        <translation>Dernier étalonnage (%1) %2 : %3</translation>
    </message>
    <message>
        <source>tower block</source>
        <translation>bloc-tour</translation>
    </message>
    <message>
        <source>line grid</source>
        <translation>mire à lignes</translation>
    </message>
    <message>
        <source>The saved calibration has no date; calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>L&apos;étalonnage enregistré n&apos;a pas de date ; étalonnez à nouveau le dispositif (Ctrl+Maj+K).</translation>
    </message>
    <message>
        <source>The calibration is %1 days old (more than %2); calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>L&apos;étalonnage date de %1 jours (plus de %2) ; étalonnez à nouveau le dispositif (Ctrl+Maj+K).</translation>
    </message>
    <message>
        <source>%1 is not in the saved calibration; calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>%1 ne figure pas dans l&apos;étalonnage enregistré ; étalonnez à nouveau le dispositif (Ctrl+Maj+K).</translation>
    </message>
    <message>
        <source>%1 was replaced (serial %2, calibrated %3); calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>%1 a été remplacée (numéro de série %2, étalonnée : %3) ; étalonnez à nouveau le dispositif (Ctrl+Maj+K).</translation>
    </message>
</context>
<context>
    <name>Stages</name>
    <message>
        <source>Load mesh</source>
        <translation>Charger le maillage</translation>
    </message>
    <message>
        <source>no mesh file chosen: open a mesh (STL, PLY or OBJ)</source>
        <translation>aucun fichier de maillage choisi : ouvrez un maillage (STL, PLY ou OBJ)</translation>
    </message>
    <message>
        <source>reading %1</source>
        <translation>lecture de %1</translation>
    </message>
    <message>
        <source>%1 triangles, area %2 cm², %3, %4 boundary edges</source>
        <translation>%1 triangles, surface %2 cm², %3, %4 arêtes de bord</translation>
    </message>
    <message>
        <source>watertight, volume %1 cm³</source>
        <translation>fermé, volume %1 cm³</translation>
    </message>
    <message>
        <source>not watertight</source>
        <translation>non fermé</translation>
    </message>
    <message>
        <source>Check mesh</source>
        <translation>Vérifier le maillage</translation>
    </message>
    <message>
        <source>%1 cameras averaged, %2 valid depth pixels</source>
        <translation>%1 caméras moyennées, %2 pixels de profondeur valides</translation>
    </message>
    <message>
        <source>Average depth frames</source>
        <translation>Moyenner les images de profondeur</translation>
    </message>
    <message>
        <source>no capture: open a session or capture one</source>
        <translation>aucune acquisition : ouvrez une session ou effectuez une acquisition</translation>
    </message>
    <message>
        <source>min_valid_mm must be below max_valid_mm</source>
        <translation>min_valid_mm doit être inférieur à max_valid_mm</translation>
    </message>
    <message>
        <source>Measure foot</source>
        <translation>Mesurer le pied</translation>
    </message>
    <message>
        <source>ball_from_fraction (%1) must be smaller than ball_to_fraction (%2)</source>
        <translation>ball_from_fraction (%1) doit être inférieur à ball_to_fraction (%2)</translation>
    </message>
    <message>
        <source>min_foot_length_mm (%1) must be smaller than max_foot_length_mm (%2)</source>
        <translation>min_foot_length_mm (%1) doit être inférieur à max_foot_length_mm (%2)</translation>
    </message>
    <message>
        <source>talus_fraction (%1) must be smaller than instep_fraction (%2): the talus point lies behind the instep point</source>
        <translation>talus_fraction (%1) doit être inférieur à instep_fraction (%2) : le point du talus se trouve en arrière du point du cou-de-pied</translation>
    </message>
    <message>
        <source>finding landmarks</source>
        <translation>recherche des repères anatomiques</translation>
    </message>
    <message>
        <source>%1 foot: chosen in the options</source>
        <translation>pied %1 : choisi dans les options</translation>
    </message>
    <message>
        <source>measuring girths</source>
        <translation>mesure des tours</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points</source>
        <translation>%1 nuages de points, %2 points</translation>
    </message>
    <message>
        <source>Depth to clouds (band-pass)</source>
        <translation>Convertir la profondeur en nuages de points (passe-bande)</translation>
    </message>
    <message>
        <source>z_min_mm must be below z_max_mm</source>
        <translation>z_min_mm doit être inférieur à z_max_mm</translation>
    </message>
    <message>
        <source>tower calibration of %1 cameras, mean residual %2 mm (%3)</source>
        <translation>étalonnage par la tour de %1 caméras, résidu moyen %2 mm (%3)</translation>
    </message>
    <message>
        <source>Tower-block calibration</source>
        <translation>Étalonnage par bloc-tour</translation>
    </message>
    <message>
        <source>min_radius_px must be below max_radius_px</source>
        <translation>min_radius_px doit être inférieur à max_radius_px</translation>
    </message>
    <message>
        <source>Apply the calibration</source>
        <translation>Appliquer l&apos;étalonnage</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Pied gauche</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Pied droit</translation>
    </message>
    <message>
        <source>%1: %2 of %3 depth pixels removed (IR threshold %4)</source>
        <translation>%1 : %2 pixels de profondeur sur %3 supprimés (seuil IR %4)</translation>
    </message>
    <message>
        <source>Reflection filter: camera %1 has no IR image of %2 x %3 pixels to go with its depth; capture the IR frames or turn the filter off.</source>
        <translation>Filtre de reflets : la caméra %1 n&apos;a pas d&apos;image IR de %2 x %3 pixels correspondant à sa profondeur ; acquérez les images IR ou désactivez le filtre.</translation>
    </message>
    <message>
        <source>Reflection filter (IR Otsu mask)</source>
        <translation>Filtre de reflets (masque IR d&apos;Otsu)</translation>
    </message>
    <message>
        <source>opening_kernel_px must be odd</source>
        <translation>opening_kernel_px doit être impair</translation>
    </message>
    <message>
        <source>Stand the foot on the platform</source>
        <translation>Poser le pied sur la plateforme</translation>
    </message>
    <message>
        <source>Fill the top and the sole</source>
        <translation>Combler le dessus et la plante</translation>
    </message>
    <message>
        <source>%1 points on top, %2 under the sole</source>
        <translation>%1 points sur le dessus, %2 sous la plante</translation>
    </message>
    <message>
        <source>Poisson mesh</source>
        <translation>Maillage de Poisson</translation>
    </message>
    <message>
        <source>Hoppe surface</source>
        <translation>Surface de Hoppe</translation>
    </message>
    <message>
        <source>HSI segmentation</source>
        <translation>Segmentation HSI</translation>
    </message>
    <message>
        <source>Line-grid calibration</source>
        <translation>Étalonnage par grille de lignes</translation>
    </message>
    <message>
        <source>Reconstruction by projection</source>
        <translation>Reconstruction par projection</translation>
    </message>
    <message>
        <source>Surface voxels of one foot</source>
        <translation>Voxels de surface d&apos;un pied</translation>
    </message>
    <message>
        <source>Load point clouds</source>
        <translation>Charger les nuages de points</translation>
    </message>
    <message>
        <source>choose the cloud files (PLY or PCD), one per view</source>
        <translation>choisissez les fichiers de nuages (PLY ou PCD), un par vue</translation>
    </message>
    <message>
        <source>There is no %1 foot in this capture (the registration&apos;s &apos;feet&apos; option leaves it out).</source>
        <translation>Il n&apos;y a pas de pied %1 dans cette acquisition (l&apos;option « pieds » du recalage l&apos;exclut).</translation>
    </message>
    <message>
        <source>Calibrate the camera (chessboard)</source>
        <translation>Étalonner la caméra (damier)</translation>
    </message>
    <message>
        <source>Dense matching along the epipolar lines</source>
        <translation>Appariement dense le long des lignes épipolaires</translation>
    </message>
    <message>
        <source>Scale from the marker</source>
        <translation>Échelle à partir du marqueur</translation>
    </message>
    <message>
        <source>Reconstruct from two photos</source>
        <translation>Reconstruire à partir de deux photos</translation>
    </message>
    <message>
        <source>Measure the wound</source>
        <translation>Mesurer la plaie</translation>
    </message>
    <message>
        <source>Mesh the wound region</source>
        <translation>Mailler la région de la plaie</translation>
    </message>
    <message>
        <source>Load wound photo</source>
        <translation>Charger la photo de la plaie</translation>
    </message>
    <message>
        <source>Wound segmentation</source>
        <translation>Segmentation de la plaie</translation>
    </message>
    <message>
        <source>loading the wound knowledge</source>
        <translation>chargement des connaissances sur les plaies</translation>
    </message>
    <message>
        <source>segmenting (%1)</source>
        <translation>segmentation (%1)</translation>
    </message>
    <message>
        <source>no wound found; check the photo or draw the outline</source>
        <translation>aucune plaie trouvée ; vérifiez la photo ou tracez le contour</translation>
    </message>
    <message>
        <source>Tissue classes and WBP score</source>
        <translation>Classes de tissus et score WBP</translation>
    </message>
    <message>
        <source>classifying wound tissue</source>
        <translation>classification des tissus de la plaie</translation>
    </message>
    <message>
        <source>Tissue classes and WBP score of the wound</source>
        <translation>Classes de tissus et score WBP de la plaie</translation>
    </message>
    <message>
        <source>classifying the wound bed&apos;s tissue</source>
        <translation>classification des tissus du lit de la plaie</translation>
    </message>
    <message>
        <source>loading the wound network</source>
        <translation>chargement du réseau de segmentation des plaies</translation>
    </message>
    <message>
        <source>%1; the feet are meshed from the visual hull only</source>
        <translation>%1 ; les pieds sont maillés à partir de l&apos;enveloppe visuelle seule</translation>
    </message>
    <message>
        <source>fusion with the RGB-D clouds is off (rgbd.fuse)</source>
        <translation>la fusion avec les nuages RGB-D est désactivée (rgbd.fuse)</translation>
    </message>
    <message>
        <source>no session folder, so no RGB-D clouds</source>
        <translation>pas de dossier de session, donc pas de nuages RGB-D</translation>
    </message>
    <message>
        <source>the session has no RGB-D clouds (session.json &quot;rgbd&quot;.&quot;clouds&quot;)</source>
        <translation>la session n&apos;a pas de nuages RGB-D (session.json &quot;rgbd&quot;.&quot;clouds&quot;)</translation>
    </message>
    <message>
        <source>RGB-D cloud of %1 not usable: %2</source>
        <translation>nuage RGB-D de %1 inutilisable : %2</translation>
    </message>
    <message>
        <source>the RGB-D clouds could not be registered (%1); check that they are in the platform&apos;s world frame, in mm</source>
        <translation>les nuages RGB-D n&apos;ont pas pu être recalés (%1) ; vérifiez qu&apos;ils sont dans le repère monde de la plateforme, en mm</translation>
    </message>
    <message>
        <source>%1 RGB-D views, %2 points; registered feet: left %3, right %4 points</source>
        <translation>%1 vues RGB-D, %2 points ; pieds recalés : gauche %3, droit %4 points</translation>
    </message>
    <message>
        <source>RGB-D clouds of the session</source>
        <translation>Nuages RGB-D de la session</translation>
    </message>
    <message>
        <source>%1 foot: %2; meshed from the visual hull only</source>
        <translation>pied %1 : %2 ; maillé à partir de l&apos;enveloppe visuelle seule</translation>
    </message>
    <message>
        <source>only %1 RGB-D points</source>
        <translation>seulement %1 points RGB-D</translation>
    </message>
    <message>
        <source>the RGB-D points have no normals</source>
        <translation>les points RGB-D n&apos;ont pas de normales</translation>
    </message>
    <message>
        <source>overlap %1 %, residual %2 mm, correction %3 mm / %4 deg</source>
        <translation>recouvrement %1 %, résidu %2 mm, correction %3 mm / %4°</translation>
    </message>
    <message>
        <source>the RGB-D points do not fit the hull (%1; limits: overlap %2 %, residual %3 mm, %4 mm, %5 deg): the clouds are probably in another frame or of another foot; check the RGB-D calibration</source>
        <translation>les points RGB-D ne correspondent pas à l&apos;enveloppe (%1 ; limites : recouvrement %2 %, résidu %3 mm, %4 mm, %5°) : les nuages sont probablement dans un autre repère ou d&apos;un autre pied ; vérifiez l&apos;étalonnage RGB-D</translation>
    </message>
    <message>
        <source>%1 foot fused: %2 depth points + %3 of %4 hull points, %5 hull points in seen free space dropped (%6)</source>
        <translation>pied %1 fusionné : %2 points de profondeur + %3 sur %4 points de l&apos;enveloppe, %5 points de l&apos;enveloppe dans l&apos;espace libre observé écartés (%6)</translation>
    </message>
    <message>
        <source>Fuse RGB-D and hull</source>
        <translation>Fusion RGB-D et enveloppe</translation>
    </message>
    <message>
        <source>fine_correspondence_mm must not exceed coarse_correspondence_mm</source>
        <translation>fine_correspondence_mm ne doit pas dépasser coarse_correspondence_mm</translation>
    </message>
    <message>
        <source>%1 foot: hull only (%2)</source>
        <translation>pied %1 : enveloppe seule (%2)</translation>
    </message>
    <message>
        <source>Foot surface</source>
        <translation>Surface du pied</translation>
    </message>
    <message>
        <source>final surface reprojected into %1 views: IoU min %2</source>
        <translation>surface finale reprojetée dans %1 vues : IoU min %2</translation>
    </message>
    <message>
        <source>Surface reprojection IoU</source>
        <translation>IoU de reprojection de la surface</translation>
    </message>
    <message>
        <source>; saved by the calibration wizard on %1</source>
        <translation> ; enregistré par l&apos;assistant d&apos;étalonnage le %1</translation>
    </message>
    <message>
        <source>; computed from the session&apos;s tower frames</source>
        <translation> ; calculé à partir des images du bloc-tour de la session</translation>
    </message>
    <message>
        <source>Rig calibration (tower block)</source>
        <translation>Étalonnage du dispositif (bloc-tour)</translation>
    </message>
    <message>
        <source>choose the session folder (option &apos;session&apos;)</source>
        <translation>choisissez le dossier de la session (option « session »)</translation>
    </message>
    <message>
        <source>Bundle adjustment of all photos</source>
        <translation>Ajustement de faisceaux de toutes les photos</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points; files in %3 (inferred from their extent)</source>
        <translation>%1 nuages, %2 points ; fichiers en %3 (déduit de leur étendue)</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points; files in %3 (given)</source>
        <translation>%1 nuages, %2 points ; fichiers en %3 (indiqué)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <source>%1: value %2%4, limit %3%4</source>
        <translation>%1 : valeur %2%4, limite %3%4</translation>
    </message>
    <message>
        <source>The left and right foot lengths differ by %1 mm (more than %2 mm): check the capture or the landmarks of both feet</source>
        <translation>Les longueurs des pieds gauche et droit diffèrent de %1 mm (plus de %2 mm) : vérifiez l&apos;acquisition ou les repères des deux pieds</translation>
    </message>
    <message>
        <source>%1 foot: %2 / foot length is %3, below the adult range (at least %4): check the mesh and the landmarks</source>
        <translation>pied %1 : %2 / longueur du pied vaut %3, sous la plage adulte (au moins %4) : vérifiez le maillage et les repères</translation>
    </message>
    <message>
        <source>%1 foot: %2 / foot length is %3, above the adult range (at most %4): check the mesh and the landmarks</source>
        <translation>pied %1 : %2 / longueur du pied vaut %3, au-dessus de la plage adulte (au plus %4) : vérifiez le maillage et les repères</translation>
    </message>
    <message>
        <source>%1 foot: only %2 of %3 views registered (at least %4 must cover the foot): parts of the surface are guessed; capture again</source>
        <translation>pied %1 : seulement %2 vues sur %3 recalées (au moins %4 doivent couvrir le pied) : des parties de la surface sont devinées ; refaites l&apos;acquisition</translation>
    </message>
    <message>
        <source>%1 foot: view %2 fits the others with a residual of %3 mm (more than %4 mm): the foot may have moved or the calibration is off</source>
        <translation>pied %1 : la vue %2 s&apos;accorde aux autres avec un résidu de %3 mm (plus de %4 mm) : le pied a pu bouger ou l&apos;étalonnage est faux</translation>
    </message>
    <message>
        <source>%1 foot: the sole is missing (floor contact covers %2 % of length x width, at least %3 % expected): the girths round the sole are not reliable</source>
        <translation>pied %1 : la plante manque (le contact avec le sol couvre %2 % de longueur x largeur, au moins %3 % attendus) : les tours autour de la plante ne sont pas fiables</translation>
    </message>
    <message>
        <source>The registration kept none of the %1 points of the %2 foot: the platform cut and the isolated-point filter removed them all. The cloud may be too sparse (see register.outlier_radius_mm and register.outlier_min_neighbours), below the platform or in other units (--units); check the cloud files.</source>
        <translation>Le recalage n&apos;a gardé aucun des %1 points du pied %2 : la coupe de la plateforme et le filtre des points isolés les ont tous supprimés. Le nuage est peut-être trop clairsemé (voir register.outlier_radius_mm et register.outlier_min_neighbours), sous la plateforme ou dans d&apos;autres unités (--units) ; vérifiez les fichiers de nuages.</translation>
    </message>
    <message>
        <source>%1 foot: only %2 of its %3 views registered: the foot may be seen from one side only and the other guessed; capture again</source>
        <translation>pied %1 : seulement %2 de ses %3 vues recalées : le pied n&apos;est peut-être vu que d&apos;un côté et l&apos;autre est deviné ; refaites la capture</translation>
    </message>
</context>
<context>
    <name>Tissue</name>
    <message>
        <source>Granulation</source>
        <translation>Granulation</translation>
    </message>
    <message>
        <source>Slough (fibrin)</source>
        <translation>Fibrine</translation>
    </message>
    <message>
        <source>Necrosis</source>
        <translation>Nécrose</translation>
    </message>
    <message>
        <source>Other (white)</source>
        <translation>Autre (blanc)</translation>
    </message>
</context>
<context>
    <name>Workflows</name>
    <message>
        <source>Foot scan</source>
        <translation>Numérisation du pied</translation>
    </message>
    <message>
        <source>Scan both feet, review the mesh, landmarks and girths, export them.</source>
        <translation>Numérisez les deux pieds, vérifiez le maillage, les repères anatomiques et les tours, puis exportez-les.</translation>
    </message>
    <message>
        <source>Wound review</source>
        <translation>Examen de plaie</translation>
    </message>
    <message>
        <source>Review a skin ulcer in 3D and follow its area, depth and volume.</source>
        <translation>Examinez un ulcère cutané en 3D et suivez l&apos;évolution de sa surface, de sa profondeur et de son volume.</translation>
    </message>
</context>
<context>
    <name>geometry</name>
    <message>
        <source>Register the %1 foot: only %2 of its %3 views fit (at least %4 needed; refused: %5). Check the clouds&apos; poses and units, raise max_pose_error_mm or max_pose_error_deg with register.global on, or lower register.min_views.</source>
        <translation>Recalage du pied %1 : seulement %2 de ses %3 vues s&apos;accordent (au moins %4 nécessaires ; refusées : %5). Vérifiez les poses et les unités des nuages, augmentez max_pose_error_mm ou max_pose_error_deg avec register.global activé, ou baissez register.min_views.</translation>
    </message>
    <message>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message>
        <source>Smoothing the left foot (MLS)</source>
        <translation>Lissage du pied gauche (MLS)</translation>
    </message>
    <message>
        <source>Smoothing the right foot (MLS)</source>
        <translation>Lissage du pied droit (MLS)</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::OpenNI2Source</name>
    <message>
        <source>OpenNI2 depth cameras (%1 connected)</source>
        <translation>Caméras de profondeur OpenNI2 (%1 connectées)</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::SequentialCapture</name>
    <message>
        <source>%1 sent no frame for %2 s; check its cable and power, then capture again</source>
        <translation>%1 n&apos;a envoyé aucune image pendant %2 s ; vérifiez son câble et son alimentation, puis recommencez l&apos;acquisition</translation>
    </message>
    <message>
        <source>%1 disconnected during the capture; reconnect it and capture again</source>
        <translation>%1 s&apos;est déconnectée pendant l&apos;acquisition ; reconnectez-la et recommencez</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::SessionPlaybackSource</name>
    <message>
        <source>Recorded session %1 (%2 frames per camera, looped)</source>
        <translation>Session enregistrée %1 (%2 images par caméra, en boucle)</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::ThreadedSource</name>
    <message>
        <source>%1: the device stopped responding (cable or power?); reconnect it and restart the previews</source>
        <translation>%1 : l&apos;appareil ne répond plus (câble ou alimentation ?) ; reconnectez-le et relancez les aperçus</translation>
    </message>
</context>
<context>
    <name>pedis::app::AcquisitionController</name>
    <message>
        <source>&amp;Rig</source>
        <translation>&amp;Dispositif</translation>
    </message>
    <message>
        <source>Simulated RGB-D rig (4 cameras)</source>
        <translation>Dispositif RGB-D simulé (4 caméras)</translation>
    </message>
    <message>
        <source>Simulated colour rig (5 cameras)</source>
        <translation>Dispositif couleur simulé (5 caméras)</translation>
    </message>
    <message>
        <source>OpenNI2 depth cameras (%1 connected)</source>
        <translation>Caméras de profondeur OpenNI2 (%1 connectées)</translation>
    </message>
    <message>
        <source>Webcams (%1 connected)</source>
        <translation>Webcams (%1 connectées)</translation>
    </message>
    <message>
        <source>Real devices: none built in</source>
        <translation>Appareils réels : aucun intégré</translation>
    </message>
    <message>
        <source>Live &amp;previews</source>
        <translation>A&amp;perçus en direct</translation>
    </message>
    <message>
        <source>&amp;Calibrate the rig...</source>
        <translation>É&amp;talonner le dispositif...</translation>
    </message>
    <message>
        <source>Capture the &amp;feet...</source>
        <translation>Acquérir les &amp;pieds...</translation>
    </message>
    <message>
        <source>No webcam is connected; plug one in and try again.</source>
        <translation>Aucune webcam n&apos;est connectée ; branchez-en une et réessayez.</translation>
    </message>
    <message>
        <source>Live previews</source>
        <translation>Aperçus en direct</translation>
    </message>
    <message>
        <source>Folder of the new visit (%1)</source>
        <translation>Dossier de la nouvelle visite (%1)</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>étalonnage</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Étalonnage</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Acquisition</translation>
    </message>
    <message>
        <source>Saved in %1</source>
        <translation>Enregistré dans %1</translation>
    </message>
    <message>
        <source>A webcam is calibrated on its own with Calibrate &gt; Wound camera (chessboard); the webcams have no rig calibration.</source>
        <translation>Une webcam s&apos;étalonne seule avec Étalonner &gt; Caméra des plaies (damier) ; les webcams n&apos;ont pas d&apos;étalonnage de banc.</translation>
    </message>
    <message>
        <source>%1

Capture with this calibration anyway?</source>
        <translation>%1

Faire quand même l&apos;acquisition avec cet étalonnage ?</translation>
    </message>
    <message>
        <source>No calibration saved for this rig: calibrate it (Ctrl+Shift+K) before capturing</source>
        <translation>Aucun étalonnage enregistré pour ce dispositif : étalonnez-le (Ctrl+Maj+K) avant l&apos;acquisition</translation>
    </message>
    <message>
        <source>Saved in %1, copied from %2</source>
        <translation>Enregistré dans %1, copié depuis %2</translation>
    </message>
    <message>
        <source>This rig has no saved calibration. Calibrate it first (Workflow &gt; Calibrate the rig, Ctrl+Shift+K), then capture.</source>
        <translation>Ce dispositif n&apos;a pas d&apos;étalonnage enregistré. Étalonnez-le d&apos;abord (Flux de travail &gt; Étalonner le dispositif, Ctrl+Maj+K), puis faites l&apos;acquisition.</translation>
    </message>
    <message>
        <source>Calibrated from %1</source>
        <translation>Étalonné à partir de %1</translation>
    </message>
    <message>
        <source>Wound camera calibration unreadable: %1</source>
        <translation>Étalonnage de la caméra des plaies illisible : %1</translation>
    </message>
    <message>
        <source>Wound camera: calibrated from this session&apos;s chessboard photos when the pipeline runs</source>
        <translation>Caméra des plaies : étalonnée à partir des photos du damier de cette session quand le pipeline s&apos;exécute</translation>
    </message>
    <message>
        <source>No wound camera calibration: calibrate it (Calibrate &gt; Wound camera) before importing photos</source>
        <translation>Aucun étalonnage de la caméra des plaies : étalonnez-la (Étalonner &gt; Caméra des plaies) avant d&apos;importer des photos</translation>
    </message>
    <message>
        <source>from this session&apos;s chessboard photos</source>
        <translation>à partir des photos du damier de cette session</translation>
    </message>
    <message>
        <source>Wound camera %1: chessboard calibration %2, RMS %3 px (%4 photos)</source>
        <translation>Caméra des plaies %1 : étalonnage au damier %2, RMS %3 px (%4 photos)</translation>
    </message>
    <message>
        <source>Tower block calibration from this session&apos;s frames: mean residual %1 mm, %2 cameras</source>
        <translation>Étalonnage par bloc-tour à partir des images de cette session : résidu moyen %1 mm, %2 caméras</translation>
    </message>
    <message>
        <source>Line-grid calibration from this session&apos;s images: RMS %1 px, %2 cameras</source>
        <translation>Étalonnage par mire à lignes à partir des images de cette session : RMS %1 px, %2 caméras</translation>
    </message>
    <message>
        <source>%1
No calibration saved by the wizard; calibrate the rig (Ctrl+Shift+K) to reuse one</source>
        <translation>%1
Aucun étalonnage enregistré par l&apos;assistant ; étalonnez le dispositif (Ctrl+Maj+K) pour en réutiliser un</translation>
    </message>
    <message>
        <source>New &amp;visit...</source>
        <translation>Nouvelle &amp;visite...</translation>
    </message>
    <message>
        <source>Capture the open visit %1 again? Its frames are kept aside in the visit&apos;s folder; the patient and visit stay the same.</source>
        <translation>Capturer à nouveau la visite ouverte %1 ? Ses images sont mises de côté dans le dossier de la visite ; le patient et la visite restent les mêmes.</translation>
    </message>
    <message>
        <source>Capture again</source>
        <translation>Capturer à nouveau</translation>
    </message>
    <message>
        <source>New visit...</source>
        <translation>Nouvelle visite...</translation>
    </message>
    <message>
        <source>New visit</source>
        <translation>Nouvelle visite</translation>
    </message>
    <message>
        <source>Rig of this visit:</source>
        <translation>Banc de cette visite :</translation>
    </message>
    <message>
        <source>Folder of the new visit (an empty one)</source>
        <translation>Dossier de la nouvelle visite (un dossier vide)</translation>
    </message>
    <message>
        <source>Unknown rig &apos;%1&apos;; choose one of: %2.</source>
        <translation>Banc « %1 » inconnu ; choisissez parmi : %2.</translation>
    </message>
    <message>
        <source>%1 already holds a visit; choose an empty folder for the new one (or open that visit and capture it again).</source>
        <translation>%1 contient déjà une visite ; choisissez un dossier vide pour la nouvelle (ou ouvrez cette visite et capturez-la à nouveau).</translation>
    </message>
</context>
<context>
    <name>pedis::app::FootReviewController</name>
    <message>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <source>Move %1 (%2 foot)</source>
        <translation>Déplacer %1 (pied %2)</translation>
    </message>
    <message>
        <source>Set %1 (%2 foot)</source>
        <translation>Saisir %1 (pied %2)</translation>
    </message>
    <message>
        <source>Reset %1 to automatic (%2 foot)</source>
        <translation>Remettre %1 en automatique (pied %2)</translation>
    </message>
    <message>
        <source>%1 foot: the saved landmarks and values were not applied: %2</source>
        <translation>Pied %1 : les repères et valeurs enregistrés n&apos;ont pas été appliqués : %2</translation>
    </message>
    <message>
        <source>%1 on the %2 foot: measurements recomputed in %3 ms</source>
        <translation>%1 du pied %2 : mesures recalculées en %3 ms</translation>
    </message>
    <message>
        <source>%1 (%2 foot): %3
%4
Used by: %5
Drag to move it on the surface.</source>
        <translation>%1 (pied %2) : %3
%4
Utilisé par : %5
Faites-le glisser pour le déplacer sur la surface.</translation>
    </message>
    <message>
        <source>Re-measuring the %1 foot...</source>
        <translation>Nouvelle mesure du pied %1...</translation>
    </message>
    <message>
        <source>%1 foot re-measured.</source>
        <translation>Pied %1 mesuré à nouveau.</translation>
    </message>
    <message>
        <source>Both feet</source>
        <translation>Les deux pieds</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Pied gauche</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Pied droit</translation>
    </message>
</context>
<context>
    <name>pedis::app::MainWindow</name>
    <message>
        <source>Pedis</source>
        <translation>Pedis</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Open a mesh or a session to begin.</source>
        <translation>Ouvrez un maillage ou une session pour commencer.</translation>
    </message>
    <message>
        <source>Stages</source>
        <translation>Étapes</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Journal</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>&amp;Nouvelle session</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Nouvelle session</translation>
    </message>
    <message>
        <source>&amp;Open session...</source>
        <translation>&amp;Ouvrir une session...</translation>
    </message>
    <message>
        <source>Open &amp;mesh...</source>
        <translation>Ouvrir un &amp;maillage...</translation>
    </message>
    <message>
        <source>Open mesh</source>
        <translation>Ouvrir un maillage</translation>
    </message>
    <message>
        <source>Meshes (*.stl *.ply *.obj)</source>
        <translation>Maillages (*.stl *.ply *.obj)</translation>
    </message>
    <message>
        <source>Recent sessions</source>
        <translation>Sessions récentes</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>&amp;Enregistrer la session</translation>
    </message>
    <message>
        <source>&amp;Report as PDF...</source>
        <translation>&amp;Rapport en PDF...</translation>
    </message>
    <message>
        <source>&amp;Print report...</source>
        <translation>&amp;Imprimer le rapport...</translation>
    </message>
    <message>
        <source>Save session &amp;as...</source>
        <translation>Enregistrer la session &amp;sous...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Workflow</source>
        <translation>Flux de &amp;travail</translation>
    </message>
    <message>
        <source>&amp;Pipeline</source>
        <translation>&amp;Chaîne de traitement</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Exécuter</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation>&amp;Réinitialiser la caméra</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Paramètres</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Ai&amp;de</translation>
    </message>
    <message>
        <source>&amp;About Pedis</source>
        <translation>À &amp;propos de Pedis</translation>
    </message>
    <message>
        <source>Session options not applied: %1</source>
        <translation>Options de session non appliquées : %1</translation>
    </message>
    <message>
        <source>Pipeline finished.</source>
        <translation>Traitement terminé.</translation>
    </message>
    <message>
        <source>Pipeline stopped: see the stage list.</source>
        <translation>Traitement interrompu : consultez la liste des étapes.</translation>
    </message>
    <message>
        <source>Running...</source>
        <translation>Exécution en cours...</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>Ouverture de %1</translation>
    </message>
    <message>
        <source>About Pedis</source>
        <translation>À propos de Pedis</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <source>The language will change the next time Pedis starts.</source>
        <translation>La langue changera au prochain démarrage de Pedis.</translation>
    </message>
    <message>
        <source>Change options of %1</source>
        <translation>Modifier les options de %1</translation>
    </message>
    <message>
        <source>Stage options</source>
        <translation>Options de l&apos;étape</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>Mesures</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exporter</translation>
    </message>
    <message>
        <source>Foot &amp;meshes...</source>
        <translation>&amp;Maillages des pieds...</translation>
    </message>
    <message>
        <source>Export foot meshes (the file name is the folder; one file per foot)</source>
        <translation>Exporter les maillages des pieds (le nom de fichier indique le dossier ; un fichier par pied)</translation>
    </message>
    <message>
        <source>STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</source>
        <translation>STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</translation>
    </message>
    <message>
        <source>Measurements (CSV, JSON)...</source>
        <translation>Mesures (CSV, JSON)...</translation>
    </message>
    <message>
        <source>Export measurements</source>
        <translation>Exporter les mesures</translation>
    </message>
    <message>
        <source>CSV (*.csv);;JSON (*.json)</source>
        <translation>CSV (*.csv);;JSON (*.json)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>no stage</source>
        <translation>aucune étape</translation>
    </message>
    <message>
        <source>Options of %1 changed; re-running from there.</source>
        <translation>Options de %1 modifiées ; nouvelle exécution à partir de cette étape.</translation>
    </message>
    <message>
        <source>Export meshes</source>
        <translation>Exporter les maillages</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a mesh format; choose stl, ply or obj.</source>
        <translation>« %1 » n&apos;est pas un format de maillage ; choisissez stl, ply ou obj.</translation>
    </message>
    <message>
        <source>No foot has been measured yet: run the pipeline first.</source>
        <translation>Aucun pied n&apos;a encore été mesuré : lancez d&apos;abord le traitement.</translation>
    </message>
    <message>
        <source>Replace files?</source>
        <translation>Remplacer les fichiers ?</translation>
    </message>
    <message>
        <source>These files exist:
%1

Replace them?</source>
        <translation>Ces fichiers existent :
%1

Les remplacer ?</translation>
    </message>
    <message>
        <source>cannot create the folder %1; check the path and your rights</source>
        <translation>impossible de créer le dossier %1 ; vérifiez le chemin et vos droits</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exporté : %1</translation>
    </message>
    <message>
        <source>Choose a file ending in .csv or .json.</source>
        <translation>Choisissez un fichier se terminant par .csv ou .json.</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Pedis %1&lt;/h3&gt;&lt;p&gt;Foot scanning and skin-ulcer review workstation.&lt;/p&gt;&lt;p&gt;Built with Qt %2, VTK %3, PCL %4, OpenCV %5 and Eigen %6.&lt;/p&gt;&lt;p&gt;The default wound segmentation is learned from the Foot Ulcer Segmentation Challenge data (Wang et al., FUSeg, MICCAI 2021), licensed CC BY-NC 4.0: non-commercial use.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Pedis %1&lt;/h3&gt;&lt;p&gt;Poste de numérisation du pied et de suivi des ulcères cutanés.&lt;/p&gt;&lt;p&gt;Construit avec Qt %2, VTK %3, PCL %4, OpenCV %5 et Eigen %6.&lt;/p&gt;&lt;p&gt;La segmentation des plaies par défaut est apprise sur les données du Foot Ulcer Segmentation Challenge (Wang et al., FUSeg, MICCAI 2021), sous licence CC BY-NC 4.0 : usage non commercial.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>Dossiers</translation>
    </message>
    <message>
        <source>&amp;Preferences...</source>
        <translation>&amp;Préférences...</translation>
    </message>
    <message>
        <source>Records: %1</source>
        <translation>Dossiers : %1</translation>
    </message>
    <message>
        <source>Wound photo</source>
        <translation>Photo de la plaie</translation>
    </message>
    <message>
        <source>Wound measurements</source>
        <translation>Mesures de la plaie</translation>
    </message>
    <message>
        <source>&amp;Import wound photos...</source>
        <translation>&amp;Importer des photos de plaie...</translation>
    </message>
    <message>
        <source>Import wound photos</source>
        <translation>Importer des photos de plaie</translation>
    </message>
    <message>
        <source>Wound session created in %1</source>
        <translation>Session de plaie créée dans %1</translation>
    </message>
    <message>
        <source>&amp;Calibrate</source>
        <translation>É&amp;talonner</translation>
    </message>
    <message>
        <source>&amp;Wound camera (chessboard)...</source>
        <translation>Caméra des &amp;plaies (damier)...</translation>
    </message>
    <message>
        <source>Wound camera calibrated: %1 (File &gt; Import wound photos uses it)</source>
        <translation>Caméra des plaies étalonnée : %1 (Fichier &gt; Importer des photos de plaie l&apos;utilise)</translation>
    </message>
    <message>
        <source>Segmentation</source>
        <translation>Segmentation</translation>
    </message>
    <message>
        <source>HSI silhouettes on the blue background (line-grid document §2.3): the foot as seen, background darkened, outline in yellow.</source>
        <translation>Silhouettes HSI sur le fond bleu (document de la grille de lignes, §2.3) : le pied tel qu&apos;il est vu, fond assombri, contour en jaune.</translation>
    </message>
    <message>
        <source>%1 % removed, %2 % outside the band-pass</source>
        <translation>%1 % supprimés, %2 % hors du passe-bande</translation>
    </message>
    <message>
        <source>IR masks (RGB-D document §4.2: Otsu threshold of the IR image, opening; the mask selects the depth pixels). %1 removed by the mask (reflections), %2 kept but outside the band-pass; grey: the IR image.</source>
        <translation>Masques IR (document RGB-D, §4.2 : seuil d&apos;Otsu de l&apos;image IR, ouverture ; le masque sélectionne les pixels de profondeur). %1 supprimés par le masque (reflets), %2 conservés mais hors du passe-bande ; gris : l&apos;image IR.</translation>
    </message>
    <message>
        <source>3D &amp;items</source>
        <translation>&amp;Éléments 3D</translation>
    </message>
    <message>
        <source>3D items</source>
        <translation>Éléments 3D</translation>
    </message>
    <message>
        <source>Camera clouds</source>
        <translation>Nuages des caméras</translation>
    </message>
    <message>
        <source>Each camera&apos;s cloud, one colour per camera</source>
        <translation>Le nuage de chaque caméra, une couleur par caméra</translation>
    </message>
    <message>
        <source>Fused clouds</source>
        <translation>Nuages fusionnés</translation>
    </message>
    <message>
        <source>Each foot&apos;s registered (fused) cloud</source>
        <translation>Le nuage recalé (fusionné) de chaque pied</translation>
    </message>
    <message>
        <source>Meshes</source>
        <translation>Maillages</translation>
    </message>
    <message>
        <source>Each foot&apos;s mesh with its girths and landmarks</source>
        <translation>Le maillage de chaque pied avec ses périmètres et ses repères</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Pied gauche</translation>
    </message>
    <message>
        <source>Everything of the left foot</source>
        <translation>Tout le pied gauche</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Pied droit</translation>
    </message>
    <message>
        <source>Everything of the right foot</source>
        <translation>Tout le pied droit</translation>
    </message>
    <message>
        <source>Stop the running stages (Esc); finished results are kept</source>
        <translation>Arrêter les étapes en cours (Échap) ; les résultats terminés sont conservés</translation>
    </message>
    <message>
        <source>%1 - Pedis</source>
        <translation>%1 - Pedis</translation>
    </message>
    <message>
        <source>Save the changes before opening another session?</source>
        <translation>Enregistrer les modifications avant d&apos;ouvrir une autre session ?</translation>
    </message>
    <message>
        <source>The session was saved before attaching it: the records keep the values on screen.</source>
        <translation>La session a été enregistrée avant d&apos;être rattachée : les dossiers gardent les valeurs affichées.</translation>
    </message>
    <message>
        <source>Save the changes before starting a new session?</source>
        <translation>Enregistrer les modifications avant de commencer une nouvelle session ?</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>Ouvrir le dossier de session</translation>
    </message>
    <message>
        <source>Save the changes before opening a mesh?</source>
        <translation>Enregistrer les modifications avant d&apos;ouvrir un maillage ?</translation>
    </message>
    <message>
        <source>Save the changes before switching to another workflow?</source>
        <translation>Enregistrer les modifications avant de changer de flux de travail ?</translation>
    </message>
    <message>
        <source>Save the changes before opening the new capture?</source>
        <translation>Enregistrer les modifications avant d&apos;ouvrir la nouvelle acquisition ?</translation>
    </message>
    <message>
        <source>(the values on screen, with their unsaved changes)</source>
        <translation>(les valeurs affichées, avec leurs modifications non enregistrées)</translation>
    </message>
    <message>
        <source>Save the changes before opening the new wound session?</source>
        <translation>Enregistrer les modifications avant d&apos;ouvrir la nouvelle session de plaie ?</translation>
    </message>
    <message>
        <source>A pipeline is running. Save the changes before quitting? The run is stopped.</source>
        <translation>Un pipeline est en cours. Enregistrer les modifications avant de quitter ? Le calcul est arrêté.</translation>
    </message>
    <message>
        <source>Save the changes before quitting?</source>
        <translation>Enregistrer les modifications avant de quitter ?</translation>
    </message>
</context>
<context>
    <name>pedis::app::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Préférences</translation>
    </message>
    <message>
        <source>Records database</source>
        <translation>Base des dossiers</translation>
    </message>
    <message>
        <source>SQLite file on this workstation</source>
        <translation>Fichier SQLite sur ce poste</translation>
    </message>
    <message>
        <source>PostgreSQL database shared by the clinic</source>
        <translation>Base PostgreSQL partagée par la clinique</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Parcourir...</translation>
    </message>
    <message>
        <source>Not saved: used until Pedis quits. To connect at start-up, put it in ~/.pgpass (mode 0600) or in the environment variable PEDIS_PG_PASSWORD.</source>
        <translation>Non enregistré : utilisé jusqu&apos;à la fermeture de Pedis. Pour se connecter au démarrage, mettez-le dans ~/.pgpass (mode 0600) ou dans la variable d&apos;environnement PEDIS_PG_PASSWORD.</translation>
    </message>
    <message>
        <source>Test connection</source>
        <translation>Tester la connexion</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>Hôte</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Base de données</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Utilisateur</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Mot de passe</translation>
    </message>
    <message>
        <source>General</source>
        <translation>Général</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>off</source>
        <translation>désactivée</translation>
    </message>
    <message>
        <source>Language (at the next start)</source>
        <translation>Langue (au prochain démarrage)</translation>
    </message>
    <message>
        <source>Autosave the open session after</source>
        <translation>Sauvegarder automatiquement la session ouverte après</translation>
    </message>
    <message>
        <source>Records database file</source>
        <translation>Fichier de la base des dossiers</translation>
    </message>
    <message>
        <source>SQLite (*.sqlite *.db)</source>
        <translation>SQLite (*.sqlite *.db)</translation>
    </message>
    <message>
        <source>Give the PostgreSQL server&apos;s host name or address.</source>
        <translation>Indiquez le nom d&apos;hôte ou l&apos;adresse du serveur PostgreSQL.</translation>
    </message>
    <message>
        <source>Give the name of the clinic&apos;s database.</source>
        <translation>Indiquez le nom de la base de données de la clinique.</translation>
    </message>
    <message>
        <source>Connecting...</source>
        <translation>Connexion...</translation>
    </message>
    <message>
        <source>Connected to %1 (records schema version %2).</source>
        <translation>Connecté à %1 (version du schéma des dossiers %2).</translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation>Connexion impossible : %1</translation>
    </message>
    <message>
        <source>After each edit of the open session, its autosave is written this long after it (1 s, the default: half a second after it), so that a crash loses no edit. Off: only Save keeps the edits.</source>
        <translation>Après chaque modification de la session ouverte, sa sauvegarde automatique est écrite après ce délai (1 s, la valeur par défaut : une demi-seconde après), afin qu&apos;un plantage ne perde aucune modification. Désactivé : seul Enregistrer conserve les modifications.</translation>
    </message>
</context>
<context>
    <name>pedis::app::RecordsPage</name>
    <message>
        <source>Search patients</source>
        <translation>Rechercher des patients</translation>
    </message>
    <message>
        <source>Add patient...</source>
        <translation>Ajouter un patient...</translation>
    </message>
    <message>
        <source>Visit, scan or note</source>
        <translation>Visite, scan ou note</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Détails</translation>
    </message>
    <message>
        <source>Add visit...</source>
        <translation>Ajouter une visite...</translation>
    </message>
    <message>
        <source>Add note...</source>
        <translation>Ajouter une note...</translation>
    </message>
    <message>
        <source>Attach open session</source>
        <translation>Rattacher la session ouverte</translation>
    </message>
    <message>
        <source>Records the session open in the main window, with its measurements, as a scan of the selected visit.</source>
        <translation>Enregistre la session ouverte dans la fenêtre principale, avec ses mesures, comme scan de la visite sélectionnée.</translation>
    </message>
    <message>
        <source>Open scan&apos;s session</source>
        <translation>Ouvrir la session du scan</translation>
    </message>
    <message>
        <source>Wound area</source>
        <translation>Surface de la plaie</translation>
    </message>
    <message>
        <source>Wound depth</source>
        <translation>Profondeur de la plaie</translation>
    </message>
    <message>
        <source>Wound volume</source>
        <translation>Volume de la plaie</translation>
    </message>
    <message>
        <source>Visit A</source>
        <translation>Visite A</translation>
    </message>
    <message>
        <source>Visit B</source>
        <translation>Visite B</translation>
    </message>
    <message>
        <source>Foot measurements</source>
        <translation>Mesures du pied</translation>
    </message>
    <message>
        <source>Compare visits</source>
        <translation>Comparer des visites</translation>
    </message>
    <message>
        <source>Records: not connected.</source>
        <translation>Dossiers : non connecté.</translation>
    </message>
    <message>
        <source>Records: cannot connect: %1</source>
        <translation>Dossiers : connexion impossible : %1</translation>
    </message>
    <message>
        <source>Records: %1</source>
        <translation>Dossiers : %1</translation>
    </message>
    <message>
        <source>Records database: %1</source>
        <translation>Base des dossiers : %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>Add patient</source>
        <translation>Ajouter un patient</translation>
    </message>
    <message>
        <source>connect to a records database first (Settings &gt; Preferences)</source>
        <translation>connectez-vous d&apos;abord à une base des dossiers (Réglages &gt; Préférences)</translation>
    </message>
    <message>
        <source>give the patient&apos;s identifier and family name</source>
        <translation>indiquez l&apos;identifiant et le nom de famille du patient</translation>
    </message>
    <message>
        <source>Patient added.</source>
        <translation>Patient ajouté.</translation>
    </message>
    <message>
        <source>Add visit</source>
        <translation>Ajouter une visite</translation>
    </message>
    <message>
        <source>select a patient first</source>
        <translation>sélectionnez d&apos;abord un patient</translation>
    </message>
    <message>
        <source>choose the visit&apos;s date</source>
        <translation>choisissez la date de la visite</translation>
    </message>
    <message>
        <source>Visit %1 added.</source>
        <translation>Visite %1 ajoutée.</translation>
    </message>
    <message>
        <source>Add note</source>
        <translation>Ajouter une note</translation>
    </message>
    <message>
        <source>the note is empty</source>
        <translation>la note est vide</translation>
    </message>
    <message>
        <source>Note added.</source>
        <translation>Note ajoutée.</translation>
    </message>
    <message>
        <source>Attach session</source>
        <translation>Rattacher la session</translation>
    </message>
    <message>
        <source>open or save a session first</source>
        <translation>ouvrez ou enregistrez d&apos;abord une session</translation>
    </message>
    <message>
        <source>select the visit the session belongs to</source>
        <translation>sélectionnez la visite à laquelle appartient la session</translation>
    </message>
    <message>
        <source>Session attached to the visit.</source>
        <translation>Session rattachée à la visite.</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>Dossiers</translation>
    </message>
    <message>
        <source>Visit %1</source>
        <translation>Visite %1</translation>
    </message>
    <message>
        <source>Wound scan</source>
        <translation>Scan de la plaie</translation>
    </message>
    <message>
        <source>Foot scan</source>
        <translation>Scan du pied</translation>
    </message>
    <message numerus="yes">
        <source>%n measurement(s); double-click to open the session</source>
        <translation>
            <numerusform>%n mesure ; double-cliquez pour ouvrir la session</numerusform>
            <numerusform>%n mesures ; double-cliquez pour ouvrir la session</numerusform>
        </translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Note</translation>
    </message>
    <message>
        <source>Visit %1 (%2)</source>
        <translation>Visite %1 (%2)</translation>
    </message>
    <message>
        <source>Follow-up</source>
        <translation>Suivi</translation>
    </message>
    <message>
        <source>Visit</source>
        <translation>Visite</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <source>Day</source>
        <translation>Jour</translation>
    </message>
    <message>
        <source>Value [%1]</source>
        <translation>Valeur [%1]</translation>
    </message>
    <message>
        <source>From previous [%]</source>
        <translation>Depuis la précédente [%]</translation>
    </message>
    <message>
        <source>From first [%]</source>
        <translation>Depuis la première [%]</translation>
    </message>
    <message>
        <source>Measurement</source>
        <translation>Mesure</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Côté</translation>
    </message>
    <message>
        <source>Visit %1
%2</source>
        <translation>Visite %1
%2</translation>
    </message>
    <message>
        <source>Change, last from first [%]</source>
        <translation>Variation, dernière par rapport à la première [%]</translation>
    </message>
    <message>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <source>Difference B - A</source>
        <translation>Différence B - A</translation>
    </message>
    <message>
        <source>Change [%]</source>
        <translation>Variation [%]</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Ouvrir la session</translation>
    </message>
    <message>
        <source>the session folder %1 is not there any more; was it moved to another disk?</source>
        <translation>le dossier de session %1 n&apos;existe plus ; a-t-il été déplacé sur un autre disque ?</translation>
    </message>
    <message>
        <source>YYYY-MM-DD</source>
        <translation>AAAA-MM-JJ</translation>
    </message>
    <message>
        <source>Identifier (MRN)</source>
        <translation>Identifiant (IPP)</translation>
    </message>
    <message>
        <source>Family name</source>
        <translation>Nom de famille</translation>
    </message>
    <message>
        <source>Given name</source>
        <translation>Prénom</translation>
    </message>
    <message>
        <source>Birth date</source>
        <translation>Date de naissance</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Sexe</translation>
    </message>
    <message>
        <source>Date of the visit</source>
        <translation>Date de la visite</translation>
    </message>
    <message>
        <source>Note about the patient:</source>
        <translation>Note sur le patient :</translation>
    </message>
    <message>
        <source>Note about the selected visit:</source>
        <translation>Note sur la visite sélectionnée :</translation>
    </message>
    <message>
        <source>Anatomical site (optional, e.g. left heel):</source>
        <translation>Site anatomique (facultatif, p. ex. talon gauche) :</translation>
    </message>
    <message>
        <source>Left foot: %1</source>
        <translation>Pied gauche : %1</translation>
    </message>
    <message>
        <source>Right foot: %1</source>
        <translation>Pied droit : %1</translation>
    </message>
    <message>
        <source>Records: connecting to %1...</source>
        <translation>Dossiers : connexion à %1...</translation>
    </message>
    <message>
        <source>the session was not saved; save it to attach the values on screen</source>
        <translation>la session n&apos;a pas été enregistrée ; enregistrez-la pour rattacher les valeurs affichées</translation>
    </message>
    <message>
        <source>the session has no measurements yet: run its pipeline (Pipeline &gt; Run) and save the session, then attach it</source>
        <translation>la session n&apos;a pas encore de mesures : lancez son pipeline (Pipeline &gt; Lancer) et enregistrez la session, puis rattachez-la</translation>
    </message>
</context>
<context>
    <name>pedis::app::ReportController</name>
    <message>
        <source>The report has no follow-up plot: %1</source>
        <translation>Le rapport n&apos;a pas de courbe de suivi : %1</translation>
    </message>
    <message>
        <source>Report printed to %1</source>
        <translation>Rapport imprimé dans %1</translation>
    </message>
    <message>
        <source>Report sent to the printer %1</source>
        <translation>Rapport envoyé à l&apos;imprimante %1</translation>
    </message>
    <message>
        <source>Report as PDF</source>
        <translation>Rapport en PDF</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Rapport</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Rapport écrit dans %1</translation>
    </message>
    <message>
        <source>Print report</source>
        <translation>Imprimer le rapport</translation>
    </message>
    <message>
        <source>(the review on screen; it is not saved as a session)</source>
        <translation>(la revue affichée ; elle n&apos;est pas enregistrée comme session)</translation>
    </message>
    <message>
        <source>(the review on screen, with its unsaved changes; the session&apos;s files are unchanged until you save)</source>
        <translation>(la revue affichée, avec ses modifications non enregistrées ; les fichiers de la session restent inchangés jusqu&apos;à l&apos;enregistrement)</translation>
    </message>
    <message>
        <source>Nothing to report yet: open a session or a mesh and run its pipeline (Pipeline &gt; Run).</source>
        <translation>Rien à rapporter pour l&apos;instant : ouvrez une session ou un maillage et lancez son pipeline (Pipeline &gt; Lancer).</translation>
    </message>
    <message>
        <source>The session has no results yet: run its pipeline (Pipeline &gt; Run), then make the report.</source>
        <translation>La session n&apos;a pas encore de résultats : lancez son pipeline (Pipeline &gt; Lancer), puis faites le rapport.</translation>
    </message>
</context>
<context>
    <name>pedis::app::SessionController</name>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Échec de la sauvegarde automatique : %1</translation>
    </message>
    <message>
        <source>Recover unsaved changes?</source>
        <translation>Récupérer les modifications non enregistrées ?</translation>
    </message>
    <message>
        <source>Pedis found changes autosaved at %1 (UTC) that were never saved, to %2.

Recover them? The saved session stays as it is until you save.</source>
        <translation>Pedis a trouvé des modifications sauvegardées automatiquement à %1 (UTC) et jamais enregistrées, pour %2.

Les récupérer ? La session enregistrée reste inchangée tant que vous n&apos;enregistrez pas.</translation>
    </message>
    <message>
        <source>a session never saved</source>
        <translation>une session jamais enregistrée</translation>
    </message>
    <message>
        <source>the session in %1</source>
        <translation>la session dans %1</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Récupérer</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Abandonner</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>Plus tard</translation>
    </message>
    <message>
        <source>An autosave was not read: %1</source>
        <translation>Une sauvegarde automatique n&apos;a pas été lue : %1</translation>
    </message>
    <message>
        <source>Recovered an autosaved session that was never saved; save it to keep it.</source>
        <translation>Session jamais enregistrée récupérée depuis la sauvegarde automatique ; enregistrez-la pour la conserver.</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Ouvrir une session</translation>
    </message>
    <message>
        <source>Recovered the autosaved changes; save the session to keep them.</source>
        <translation>Modifications sauvegardées automatiquement récupérées ; enregistrez la session pour les conserver.</translation>
    </message>
    <message>
        <source>Opened session %1</source>
        <translation>Session %1 ouverte</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Enregistrer la session</translation>
    </message>
    <message>
        <source>Replace session?</source>
        <translation>Remplacer la session ?</translation>
    </message>
    <message>
        <source>%1

Replace the session in this folder? This cannot be undone.</source>
        <translation>%1

Remplacer la session contenue dans ce dossier ? Cette action est irréversible.</translation>
    </message>
    <message>
        <source>Saved session %1</source>
        <translation>Session %1 enregistrée</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>Ouvrir le dossier de session</translation>
    </message>
    <message>
        <source>Save session in folder</source>
        <translation>Enregistrer la session dans un dossier</translation>
    </message>
    <message>
        <source>The saved landmarks were not read: %1</source>
        <translation>Les repères enregistrés n&apos;ont pas été lus : %1</translation>
    </message>
    <message>
        <source>Save changes?</source>
        <translation>Enregistrer les modifications ?</translation>
    </message>
    <message>
        <source>The session in %1 has changes that are not saved. Discard loses them.</source>
        <translation>La session dans %1 a des modifications non enregistrées. Abandonner les perd.</translation>
    </message>
    <message>
        <source>The review on screen was never saved. Discard loses it.</source>
        <translation>La revue affichée n&apos;a jamais été enregistrée. Abandonner la perd.</translation>
    </message>
    <message>
        <source>Unsaved changes discarded.</source>
        <translation>Modifications non enregistrées abandonnées.</translation>
    </message>
</context>
<context>
    <name>pedis::app::WebcamSource</name>
    <message>
        <source>Webcams through Qt Multimedia (%1 connected)</source>
        <translation>Webcams via Qt Multimedia (%1 connectées)</translation>
    </message>
    <message>
        <source>%1 is no longer connected; plug it in and restart the previews</source>
        <translation>%1 n&apos;est plus connectée ; branchez-la et relancez les aperçus</translation>
    </message>
    <message>
        <source>%1 was unplugged</source>
        <translation>%1 a été débranchée</translation>
    </message>
</context>
<context>
    <name>pedis::app::WoundReviewController</name>
    <message>
        <source>Wound outline: %1</source>
        <translation>Contour de la plaie : %1</translation>
    </message>
    <message>
        <source>Exudate score %1</source>
        <translation>Score d&apos;exsudat %1</translation>
    </message>
    <message>
        <source>The edited wound outline %1 named in wound.json is missing; the automatic outline is shown.</source>
        <translation>Le contour modifié %1 indiqué dans wound.json est introuvable ; le contour automatique est affiché.</translation>
    </message>
    <message>
        <source>Wound review unavailable: %1</source>
        <translation>Examen de la plaie indisponible : %1</translation>
    </message>
    <message>
        <source>The edited wound outline %1 is not of photo 1&apos;s size; the automatic outline is shown.</source>
        <translation>Le contour modifié %1 n&apos;a pas la taille de la photo 1 ; le contour automatique est affiché.</translation>
    </message>
    <message>
        <source>Measuring the outline...</source>
        <translation>Mesure du contour...</translation>
    </message>
    <message>
        <source>The wound outline could not be measured: %1</source>
        <translation>Le contour de la plaie n&apos;a pas pu être mesuré : %1</translation>
    </message>
    <message>
        <source>Cannot measure this outline: %1</source>
        <translation>Impossible de mesurer ce contour : %1</translation>
    </message>
    <message>
        <source>Run the wound pipeline to review a wound.</source>
        <translation>Exécutez le pipeline plaie pour examiner une plaie.</translation>
    </message>
    <message>
        <source>Length × width</source>
        <translation>Longueur × largeur</translation>
    </message>
    <message>
        <source>Wound length by wound width (see each one&apos;s definition).</source>
        <translation>Longueur de la plaie par sa largeur (voir la définition de chacune).</translation>
    </message>
    <message>
        <source>Length / width</source>
        <translation>Longueur / largeur</translation>
    </message>
    <message>
        <source>Ratio of the wound length to its width (no unit: relative shape).</source>
        <translation>Rapport de la longueur de la plaie à sa largeur (sans unité : forme relative).</translation>
    </message>
    <message>
        <source>Depth / length</source>
        <translation>Profondeur / longueur</translation>
    </message>
    <message>
        <source>Ratio of the deepest point&apos;s depth to the wound length (no unit).</source>
        <translation>Rapport de la profondeur du point le plus profond à la longueur de la plaie (sans unité).</translation>
    </message>
    <message>
        <source>Share of the wound&apos;s pixels in photo 1 classified by colour (red granulation, yellow slough, black necrosis, white infection or maceration).</source>
        <translation>Part des pixels de la plaie dans la photo 1 classés par couleur (rouge granulation, jaune fibrine, noir nécrose, blanc infection ou macération).</translation>
    </message>
    <message>
        <source>WBP tissue score</source>
        <translation>Score tissulaire WBP</translation>
    </message>
    <message>
        <source>Wound Bed Preparation tissue score: A 100 % granulation; B 50-100 % granulation with fibrin; C below 50 % granulation with fibrin; D necrosis present.</source>
        <translation>Score tissulaire de préparation du lit de la plaie : A 100 % granulation ; B 50-100 % granulation avec fibrine ; C moins de 50 % granulation avec fibrine ; D nécrose présente.</translation>
    </message>
    <message>
        <source>Exudate score</source>
        <translation>Score d&apos;exsudat</translation>
    </message>
    <message>
        <source>not assessed</source>
        <translation>non évalué</translation>
    </message>
    <message>
        <source>Entered by the clinician: 1 under control, 2 partially controlled, 3 out of control.</source>
        <translation>Saisi par le clinicien : 1 maîtrisé, 2 partiellement maîtrisé, 3 non maîtrisé.</translation>
    </message>
    <message>
        <source>Outline %1; measured in %2 s.</source>
        <translation>Contour %1 ; mesuré en %2 s.</translation>
    </message>
    <message>
        <source>edited</source>
        <translation>modifié</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>automatique</translation>
    </message>
    <message>
        <source>Automatic measurements; measuring the outline...</source>
        <translation>Mesures automatiques ; mesure du contour...</translation>
    </message>
    <message>
        <source>Depth below skin (mm)</source>
        <translation>Profondeur sous la peau (mm)</translation>
    </message>
    <message>
        <source>Depth (relative)</source>
        <translation>Profondeur (relative)</translation>
    </message>
    <message>
        <source>cannot create %1; check that you may write there</source>
        <translation>impossible de créer %1 ; vérifiez que vous pouvez y écrire</translation>
    </message>
    <message>
        <source>wound.json was not written: the current outline is not measured (%1).</source>
        <translation>wound.json n&apos;a pas été écrit : le contour actuel n&apos;est pas mesuré (%1).</translation>
    </message>
    <message>
        <source>still measuring</source>
        <translation>mesure en cours</translation>
    </message>
    <message>
        <source>The autosaved wound outline could not be read; the saved outline is shown.</source>
        <translation>Le contour de la plaie sauvegardé automatiquement n&apos;a pas pu être lu ; le contour enregistré est affiché.</translation>
    </message>
    <message>
        <source>(autosaved)</source>
        <translation>(sauvegarde automatique)</translation>
    </message>
    <message>
        <source>The depth colours could not be drawn: %1</source>
        <translation>Les couleurs de profondeur n&apos;ont pas pu être dessinées : %1</translation>
    </message>
    <message>
        <source>The saved wound review was not read: %1</source>
        <translation>La revue de plaie enregistrée n&apos;a pas été lue : %1</translation>
    </message>
</context>
<context>
    <name>pedis::calibration::CalibrationRun</name>
    <message>
        <source>no line-grid pattern description was given</source>
        <translation>aucune description de la mire à lignes n&apos;a été fournie</translation>
    </message>
    <message>
        <source>The calibration is still running; wait for it to finish.</source>
        <translation>L&apos;étalonnage est en cours ; attendez qu&apos;il se termine.</translation>
    </message>
    <message>
        <source>%1 is not calibrated; retry this camera before saving.</source>
        <translation>%1 n&apos;est pas étalonnée ; refaites cette caméra avant d&apos;enregistrer.</translation>
    </message>
    <message>
        <source>cannot create the folder %1; check the path and your rights</source>
        <translation>impossible de créer le dossier %1 ; vérifiez le chemin et vos droits</translation>
    </message>
</context>
<context>
    <name>pedis::core::Pipeline</name>
    <message>
        <source>options changed; needs to run again</source>
        <translation>options modifiées ; nouvelle exécution nécessaire</translation>
    </message>
    <message>
        <source>not run: input stage &apos;%1&apos; did not finish</source>
        <translation>non exécutée : l&apos;étape d&apos;entrée « %1 » ne s&apos;est pas terminée</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 a échoué : %2</translation>
    </message>
    <message>
        <source>waiting for a worker</source>
        <translation>en attente d&apos;un thread de calcul</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <source>done</source>
        <translation>terminée</translation>
    </message>
    <message>
        <source>%1 done in %2 s%3</source>
        <translation>%1 terminée en %2 s%3</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulée</translation>
    </message>
    <message>
        <source>%1 cancelled</source>
        <translation>%1 annulée</translation>
    </message>
</context>
<context>
    <name>pedis::core::PipelineModel</name>
    <message>
        <source>idle</source>
        <translation>inactive</translation>
    </message>
    <message>
        <source>queued</source>
        <translation>en file d&apos;attente</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <source>done</source>
        <translation>terminée</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>en échec</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulée</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Étape</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Progress (%)</source>
        <translation>Progression (%)</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Durée (s)</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Message</translation>
    </message>
</context>
<context>
    <name>pedis::measurement</name>
    <message>
        <source>Foot measurement: the mesh is empty (no triangles), so there is no foot to measure. Load or reconstruct a foot mesh first.</source>
        <translation>Mesure du pied : le maillage est vide (aucun triangle), il n&apos;y a donc aucun pied à mesurer. Chargez ou reconstruisez d&apos;abord un maillage de pied.</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh is in the &apos;%1&apos; frame, but feet are measured in the world frame of the rig (mm, Y up, Z heel to toe, sole on y = 0). Transform the mesh into the world frame first.</source>
        <translation>Mesure du pied : le maillage est dans le référentiel « %1 », mais les pieds sont mesurés dans le référentiel monde du dispositif (mm, Y vers le haut, Z du talon vers les orteils, plante sur y = 0). Transformez d&apos;abord le maillage dans le référentiel monde.</translation>
    </message>
    <message>
        <source>Foot measurement: triangle %1 refers to vertex %2, but the mesh has %3 vertices. The mesh file is corrupt: export it again.</source>
        <translation>Mesure du pied : le triangle %1 fait référence au sommet %2, mais le maillage compte %3 sommets. Le fichier de maillage est corrompu : exportez-le de nouveau.</translation>
    </message>
    <message>
        <source>Foot measurement: vertex %1 has a non-finite coordinate (NaN or infinity), so no length can be measured. The reconstruction failed there: clean the mesh or reconstruct it again.</source>
        <translation>Mesure du pied : le sommet %1 a une coordonnée non finie (NaN ou infini), aucune longueur ne peut donc être mesurée. La reconstruction a échoué à cet endroit : nettoyez le maillage ou reconstruisez-le.</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh does not stand on the platform: its lowest point is at y = %1 mm, expected 0 ± %2 mm. Heights and the sole outline are measured from y = 0: bring the mesh into the world frame of the rig (Y up, sole on y = 0) or move it down onto the platform.</source>
        <translation>Mesure du pied : le maillage ne repose pas sur la plateforme : son point le plus bas est à y = %1 mm, au lieu de 0 ± %2 mm. Les hauteurs et le contour plantaire sont mesurés à partir de y = 0 : amenez le maillage dans le référentiel monde du dispositif (Y vers le haut, plante sur y = 0) ou abaissez-le sur la plateforme.</translation>
    </message>
    <message>
        <source>Foot measurement: fewer than three mesh points lie below %1 mm, so the sole outline cannot be drawn. Check that the mesh is a foot standing on the platform.</source>
        <translation>Mesure du pied : moins de trois points du maillage se trouvent sous %1 mm, le contour plantaire ne peut donc pas être tracé. Vérifiez que le maillage représente un pied posé sur la plateforme.</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh is %1 mm long, outside the %2-%3 mm of a foot. Check that it holds one foot in millimetres (a mesh in metres needs a scale of 1000), not both feet or other objects, or widen min_foot_length_mm/max_foot_length_mm.</source>
        <translation>Mesure du pied : le maillage mesure %1 mm de long, hors de la plage %2-%3 mm d&apos;un pied. Vérifiez qu&apos;il contient un seul pied en millimètres (un maillage en mètres nécessite une échelle de 1000), et non les deux pieds ou d&apos;autres objets, ou élargissez min_foot_length_mm/max_foot_length_mm.</translation>
    </message>
    <message>
        <source>Foot measurement: the foot&apos;s long axis is %1 degrees from the platform&apos;s heel-to-toe axis (Z), more than %2. Place or rotate the mesh so that the foot points along +Z (world frame: Y up, Z heel to toe).</source>
        <translation>Mesure du pied : le grand axe du pied forme un angle de %1 degrés avec l&apos;axe talon-orteils de la plateforme (Z), soit plus de %2. Placez ou faites pivoter le maillage de sorte que le pied soit orienté selon +Z (référentiel monde : Y vers le haut, Z du talon vers les orteils).</translation>
    </message>
    <message>
        <source>Foot measurement: no sole outline point lies in the ball band (%1-%2 of the foot length). Check ball_from_fraction and ball_to_fraction.</source>
        <translation>Mesure du pied : aucun point du contour plantaire ne se trouve dans la zone métatarsienne (%1-%2 de la longueur du pied). Vérifiez ball_from_fraction et ball_to_fraction.</translation>
    </message>
    <message>
        <source>Foot measurement: the sole outline has no point on the second toe&apos;s line (%1 of the foot width from the medial border). Check second_toe_fraction.</source>
        <translation>Mesure du pied : le contour plantaire n&apos;a aucun point sur la ligne du deuxième orteil (à %1 de la largeur du pied depuis le bord médial). Vérifiez second_toe_fraction.</translation>
    </message>
    <message>
        <source>the foot axis (pternion to second toe) did not settle in %1 iterations; foot length and width may be off by a fraction of a mm</source>
        <translation>l&apos;axe du pied (du pternion au deuxième orteil) ne s&apos;est pas stabilisé en %1 itérations ; la longueur et la largeur du pied peuvent être décalées d&apos;une fraction de mm</translation>
    </message>
    <message>
        <source>Foot measurement: the foot axis is %1 degrees from the platform&apos;s heel-to-toe axis (Z), more than %2. Rotate the mesh so that the foot points along +Z.</source>
        <translation>Mesure du pied : l&apos;axe du pied forme un angle de %1 degrés avec l&apos;axe talon-orteils de la plateforme (Z), soit plus de %2. Faites pivoter le maillage de sorte que le pied soit orienté selon +Z.</translation>
    </message>
    <message>
        <source>Foot measurement: the foot is wider near its -Z end (%1 mm) than at the ball (%2 mm), so its heel seems to point towards +Z. Turn the mesh so that the toes point along +Z (world frame: Z heel to toe).</source>
        <translation>Mesure du pied : le pied est plus large près de son extrémité -Z (%1 mm) qu&apos;au niveau de l&apos;avant-pied (%2 mm), son talon semble donc orienté vers +Z. Retournez le maillage de sorte que les orteils soient orientés selon +Z (référentiel monde : Z du talon vers les orteils).</translation>
    </message>
    <message>
        <source>Foot measurement: instep_rule &apos;%1&apos; is not known: use &apos;transverse&apos; or &apos;p6_p7&apos;.</source>
        <translation>Mesure du pied : instep_rule « %1 » inconnu : utilisez « transverse » ou « p6_p7 ».</translation>
    </message>
    <message>
        <source>instep girth: the sole outline is degenerate</source>
        <translation>tour du cou-de-pied : le contour plantaire est dégénéré</translation>
    </message>
    <message>
        <source>instep girth: no plane through the instep point cuts a closed loop; check P6 (and P7) and that the mesh is closed</source>
        <translation>tour du cou-de-pied : aucun plan passant par le point du cou-de-pied ne découpe une boucle fermée ; vérifiez P6 (et P7) et que le maillage est fermé</translation>
    </message>
    <message>
        <source>Foot side &apos;%1&apos; is not known: use &apos;left&apos; or &apos;right&apos;.</source>
        <translation>Côté du pied « %1 » inconnu : utilisez « left » ou « right ».</translation>
    </message>
    <message>
        <source>Foot measurement: the vertical plane through the foot axis does not meet the top of the foot at %1 (%2 mm from the heel). The mesh has a hole there or is not a whole foot: repair the mesh or adjust the option.</source>
        <translation>Mesure du pied : le plan vertical passant par l&apos;axe du pied ne rencontre pas le dessus du pied en %1 (à %2 mm du talon). Le maillage présente un trou à cet endroit ou ne représente pas un pied entier : réparez le maillage ou ajustez l&apos;option.</translation>
    </message>
    <message>
        <source>the dorsum never gets steeper than %1 degrees (no ankle in the mesh?): P8 for the short heel girth is taken at %2 of the foot length</source>
        <translation>la pente du dos du pied ne dépasse jamais %1 degrés (cheville absente du maillage ?) : P8 pour le tour de talon court est pris à %2 de la longueur du pied</translation>
    </message>
    <message>
        <source>the heights do not rise from the metatarsus to the talus (H1 %1, H2 %2, H3 %3 mm): check P5-P7</source>
        <translation>les hauteurs n&apos;augmentent pas du métatarse au talus (H1 %1, H2 %2, H3 %3 mm) : vérifiez P5-P7</translation>
    </message>
    <message>
        <source>%1 foot: it stands on the %2 half of the platform (centroid x = %3 mm)</source>
        <translation>pied %1 : il repose sur la moitié %2 de la plateforme (barycentre x = %3 mm)</translation>
    </message>
    <message>
        <source>%1 foot: it stands across the platform&apos;s centre line (centroid x = %2 mm), so the side was taken from the longest toe, %3 mm to the %4 of the ball&apos;s mid-line</source>
        <translation>pied %1 : il chevauche la ligne médiane de la plateforme (barycentre x = %2 mm), le côté a donc été déduit de l&apos;orteil le plus long, situé à %3 mm du côté %4 de la ligne médiane de l&apos;avant-pied</translation>
    </message>
    <message>
        <source>Foot measurement: a landmark has a non-finite coordinate. Detect the landmarks again or place them on the mesh.</source>
        <translation>Mesure du pied : un repère anatomique a une coordonnée non finie. Détectez de nouveau les repères anatomiques ou placez-les sur le maillage.</translation>
    </message>
    <message>
        <source>Foot measurement: the foot axis is vertical or zero. Detect the landmarks again.</source>
        <translation>Mesure du pied : l&apos;axe du pied est vertical ou nul. Détectez de nouveau les repères anatomiques.</translation>
    </message>
    <message>
        <source>%1: the plane cuts no closed loop of the mesh (hole or landmark off the surface); the girth is not measured</source>
        <translation>%1 : le plan ne découpe aucune boucle fermée du maillage (trou ou repère anatomique hors de la surface) ; le tour n&apos;est pas mesuré</translation>
    </message>
    <message>
        <source>measurements.json: key &apos;%1&apos; is missing or is not %2. Write the file again from the foot measurement, or add the key.</source>
        <translation>measurements.json : la clé « %1 » est absente ou n&apos;est pas du type attendu (%2). Réécrivez le fichier à partir de la mesure du pied, ou ajoutez la clé.</translation>
    </message>
</context>
<context>
    <name>pedis::measurement::FootMeasurements</name>
    <message>
        <source>%1 foot: L %2 mm, W %3 mm, girths (tape) ball %4, instep %5, short heel %6 mm, heights H1 %7, H2 %8, H3 %9 mm</source>
        <translation>pied %1 : longueur %2 mm, largeur %3 mm, tours (au mètre ruban) avant-pied %4, cou-de-pied %5, talon court %6 mm, hauteurs H1 %7, H2 %8, H3 %9 mm</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction</name>
    <message>
        <source>Split into feet: there are no camera clouds; run the depth-to-clouds stage on a capture first.</source>
        <translation>Séparation des pieds : il n&apos;y a aucun nuage de points de caméra ; exécutez d&apos;abord l&apos;étape de conversion de la profondeur en nuages de points sur une acquisition.</translation>
    </message>
    <message>
        <source>Split into feet: the cloud of %1 holds a point that is not a number (point %2); check the depth images and the camera calibration.</source>
        <translation>Séparation des pieds : le nuage de points de %1 contient un point qui n&apos;est pas un nombre (point %2) ; vérifiez les images de profondeur et l&apos;étalonnage des caméras.</translation>
    </message>
    <message>
        <source>Split into feet: the camera clouds are empty; check that the cameras see the platform and that the band-pass range suits the rig.</source>
        <translation>Séparation des pieds : les nuages de points des caméras sont vides ; vérifiez que les caméras voient la plateforme et que la plage du filtre passe-bande convient au dispositif.</translation>
    </message>
    <message>
        <source>Split into feet: no foot found on the platform (%1 points above it inside the effective area); ask the subject to stand on the platform&apos;s centre.</source>
        <translation>Séparation des pieds : aucun pied trouvé sur la plateforme (%1 points au-dessus de celle-ci dans la zone utile) ; demandez au sujet de se placer au centre de la plateforme.</translation>
    </message>
    <message>
        <source>Split into feet: only one foot found - the %1 foot has %2 points (at least %3 needed); ask the subject to stand with both feet on the platform, the left foot on the +X half.</source>
        <translation>Séparation des pieds : un seul pied trouvé - le pied %1 compte %2 points (au moins %3 nécessaires) ; demandez au sujet de se tenir les deux pieds sur la plateforme, le pied gauche sur la moitié +X.</translation>
    </message>
    <message>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <source>Split into feet: the feet touch or cross the platform&apos;s mid-line (%1 of %2 points within %3 mm of x = 0); ask the subject to stand with the feet apart, one on each side of the mid-line.</source>
        <translation>Séparation des pieds : les pieds se touchent ou franchissent la ligne médiane de la plateforme (%1 points sur %2 à moins de %3 mm de x = 0) ; demandez au sujet d&apos;écarter les pieds, un de chaque côté de la ligne médiane.</translation>
    </message>
    <message>
        <source>Split into feet: the %1 foot reaches outside the %2 mm effective area (%3 of its %4 points); ask the subject to stand on the platform&apos;s centre.</source>
        <translation>Séparation des pieds : le pied %1 déborde de la zone utile de %2 mm (%3 de ses %4 points) ; demandez au sujet de se placer au centre de la plateforme.</translation>
    </message>
    <message>
        <source>Split into feet: the %1 foot has only %2 points (at least %3 needed); check the clouds and their units.</source>
        <translation>Séparation des pieds : le pied %1 n&apos;a que %2 points (au moins %3 nécessaires) ; vérifiez les nuages et leurs unités.</translation>
    </message>
    <message>
        <source>Split into feet: no floor found in any view within %1 mm and %2 degrees of the nominal floor y = 0; for clouds without a floor set register.floor=nominal (the floor is then y = 0 as given).</source>
        <translation>Séparation des pieds : aucun sol trouvé dans aucune vue à moins de %1 mm et %2 degrés du sol nominal y = 0 ; pour des nuages sans sol, réglez register.floor=nominal (le sol est alors y = 0 tel que donné).</translation>
    </message>
    <message>
        <source>nominal (y = 0 as given)</source>
        <translation>nominal (y = 0 tel que donné)</translation>
    </message>
    <message>
        <source>no points to match</source>
        <translation>aucun point à apparier</translation>
    </message>
    <message>
        <source>too few points for features at a %1 mm leaf (view %2, model %3)</source>
        <translation>trop peu de points pour les descripteurs avec une maille de %1 mm (vue %2, modèle %3)</translation>
    </message>
    <message>
        <source>no feature match puts %1 % of the view within %2 mm of the model</source>
        <translation>aucune correspondance de descripteurs ne place %1 % de la vue à moins de %2 mm du modèle</translation>
    </message>
    <message>
        <source>the best feature match moves the view by %1 mm and %2 degrees, beyond the bounds (%3 mm, %4 degrees)</source>
        <translation>la meilleure correspondance de descripteurs déplace la vue de %1 mm et %2 degrés, au-delà des bornes (%3 mm, %4 degrés)</translation>
    </message>
    <message>
        <source>%1 points within %2 mm of y = 0, at least %3 needed</source>
        <translation>%1 points à moins de %2 mm de y = 0, au moins %3 nécessaires</translation>
    </message>
    <message>
        <source>no plane with %1 points within %2 mm (best: %3)</source>
        <translation>aucun plan avec %1 points à moins de %2 mm (meilleur : %3)</translation>
    </message>
    <message>
        <source>degenerate plane</source>
        <translation>plan dégénéré</translation>
    </message>
    <message>
        <source>the best plane (tilt %1 deg, height %2 mm) is outside the tolerance</source>
        <translation>le meilleur plan (inclinaison %1°, hauteur %2 mm) est hors de la tolérance</translation>
    </message>
    <message>
        <source>the best plane covers %1 cm2, at least %2 cm2 needed (no floor in view?)</source>
        <translation>le meilleur plan couvre %1 cm2, au moins %2 cm2 nécessaires (pas de sol dans la vue ?)</translation>
    </message>
    <message>
        <source>no view has a floor</source>
        <translation>aucune vue n&apos;a de sol</translation>
    </message>
    <message>
        <source>Split into feet: no foot found on the platform (%1 points above it; %2); ask the subject to stand on the floor in view of the cameras, and check the clouds&apos; units.</source>
        <translation>Séparation des pieds : aucun pied trouvé sur la plateforme (%1 points au-dessus ; %2) ; demandez au sujet de se tenir sur le sol dans le champ des caméras, et vérifiez les unités des nuages.</translation>
    </message>
    <message>
        <source>none below the ankle cut</source>
        <translation>aucun sous la coupe de la cheville</translation>
    </message>
    <message>
        <source>the feet touch at one place (%1 mm at the sole); split by their legs</source>
        <translation>les pieds se touchent en un endroit (%1 mm à la plante) ; séparés par leurs jambes</translation>
    </message>
    <message>
        <source>Split into feet: the feet touch - one cluster on the floor is %1 x %2 mm, too wide for one foot (breadth over length above %3)%4; ask the subject to stand with the feet apart (at least %5 mm between them).</source>
        <translation>Séparation des pieds : les pieds se touchent - un amas sur le sol mesure %1 x %2 mm, trop large pour un pied (largeur sur longueur au-dessus de %3)%4 ; demandez au sujet d&apos;écarter les pieds (au moins %5 mm entre eux).</translation>
    </message>
    <message>
        <source>, in contact along %1 mm</source>
        <translation>, en contact sur %1 mm</translation>
    </message>
    <message>
        <source>%1 clusters, %2 standing on the floor, none with a sole outline %3-%4 mm long</source>
        <translation>%1 amas, %2 posés sur le sol, aucun avec un contour plantaire de %3-%4 mm de long</translation>
    </message>
    <message>
        <source>Split into feet: only one foot found - the %1 foot is missing (one cluster standing on the floor, %2 mm long, taken for the %3 foot); ask the subject to stand with both feet on the platform, the left foot on the +X half, or set register.feet=left or right for clouds of one foot.</source>
        <translation>Séparation des pieds : un seul pied trouvé - le pied %1 manque (un amas posé sur le sol, long de %2 mm, pris pour le pied %3) ; demandez au sujet de se tenir les deux pieds sur la plateforme, le pied gauche sur la moitié +X, ou réglez register.feet=left ou right pour des nuages d&apos;un seul pied.</translation>
    </message>
    <message>
        <source>given (feet=%1); anatomy: %2</source>
        <translation>donné (feet=%1) ; anatomie : %2</translation>
    </message>
    <message>
        <source>the %1 foot&apos;s anatomy (%2) suggests the other side; kept as given (feet=%1)</source>
        <translation>l&apos;anatomie du pied %1 (%2) suggère l&apos;autre côté ; gardé tel que donné (feet=%1)</translation>
    </message>
    <message>
        <source>rig convention: the left foot is the one on +X</source>
        <translation>convention du dispositif : le pied gauche est celui sur +X</translation>
    </message>
    <message>
        <source>anatomy (%1), pair %2</source>
        <translation>anatomie (%1), paire %2</translation>
    </message>
    <message>
        <source>both feet&apos;s anatomy points to the same side; the pair decided</source>
        <translation>l&apos;anatomie des deux pieds désigne le même côté ; la paire a décidé</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>référence</translation>
    </message>
    <message>
        <source>no points of this foot</source>
        <translation>aucun point de ce pied</translation>
    </message>
    <message>
        <source>only %1 points at the %2 mm voxel grid</source>
        <translation>seulement %1 points sur la grille de voxels de %2 mm</translation>
    </message>
    <message>
        <source>ICP diverged</source>
        <translation>l&apos;ICP a divergé</translation>
    </message>
    <message>
        <source>its best fit moves it by %1 mm and %2 degrees, beyond max_pose_error_mm %3 and max_pose_error_deg %4</source>
        <translation>son meilleur ajustement la déplace de %1 mm et %2 degrés, au-delà de max_pose_error_mm %3 et max_pose_error_deg %4</translation>
    </message>
    <message>
        <source>overlap %1 after ICP, below min_overlap %2</source>
        <translation>recouvrement %1 après l&apos;ICP, sous min_overlap %2</translation>
    </message>
    <message>
        <source>rms %1 mm after ICP, above max_rms_mm %2</source>
        <translation>rms %1 mm après l&apos;ICP, au-dessus de max_rms_mm %2</translation>
    </message>
    <message>
        <source>; global step: %1</source>
        <translation> ; étape globale : %1</translation>
    </message>
    <message>
        <source>subject aligned before the split: %1 of %2 views</source>
        <translation>sujet aligné avant la séparation : %1 vues sur %2</translation>
    </message>
    <message>
        <source>subject aligned before the split: %1 of %2 views (refused and left out: %3)</source>
        <translation>sujet aligné avant la séparation : %1 vues sur %2 (refusées et écartées : %3)</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1: no floor found (%2); the view is left out (its floor could not be told from the feet)</source>
        <translation>%1 : aucun sol trouvé (%2) ; la vue est écartée (son sol ne se distingue pas des pieds)</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction::FeetClouds</name>
    <message>
        <source>left foot %1 points, right foot %2 points, ICP rms up to %3 mm</source>
        <translation>pied gauche %1 points, pied droit %2 points, rms ICP jusqu&apos;à %3 mm</translation>
    </message>
    <message>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <source>; views refused (not merged): %1</source>
        <translation> ; vues refusées (non fusionnées) : %1</translation>
    </message>
    <message>
        <source>; floor fitted in %1 of %2 views (tilt up to %3 deg, height up to %4 mm)</source>
        <translation> ; sol ajusté dans %1 vues sur %2 (inclinaison jusqu&apos;à %3°, hauteur jusqu&apos;à %4 mm)</translation>
    </message>
    <message>
        <source>; floor y = 0 as given</source>
        <translation> ; sol y = 0 tel que donné</translation>
    </message>
    <message>
        <source>; %1 foot by %2 (confidence %3)</source>
        <translation> ; pied %1 par %2 (confiance %3)</translation>
    </message>
    <message>
        <source>; subject aligned before the split in %1 of %2 views</source>
        <translation> ; sujet aligné avant la séparation dans %1 vues sur %2</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction::RegisterFeetStage</name>
    <message>
        <source>Split and register the feet (ICP, MLS)</source>
        <translation>Séparer et recaler les pieds (ICP, MLS)</translation>
    </message>
    <message>
        <source>fine_correspondence_mm must not exceed max_correspondence_mm</source>
        <translation>fine_correspondence_mm ne doit pas dépasser max_correspondence_mm</translation>
    </message>
    <message>
        <source>mls_radius_mm must be at least twice output_voxel_mm</source>
        <translation>mls_radius_mm doit être au moins le double de output_voxel_mm</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedColourSource</name>
    <message>
        <source>Simulated colour rig (5 cameras, %1 x %2, blue booth)</source>
        <translation>Dispositif couleur simulé (5 caméras, %1 x %2, cabine bleue)</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedLineGridSource</name>
    <message>
        <source>Simulated colour rig (5 cameras) facing the line-grid pattern</source>
        <translation>Dispositif couleur simulé (5 caméras) face à la mire à lignes</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedRgbdSource</name>
    <message>
        <source>Simulated RGB-D rig (4 x SR300, 640 x 480, 30 fps per camera)</source>
        <translation>Dispositif RGB-D simulé (4 x SR300, 640 x 480, 30 fps par caméra)</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedWoundCamera</name>
    <message>
        <source>Simulated wound camera (leg with an ulcer and a marker)</source>
        <translation>Caméra de plaie simulée (jambe avec un ulcère et un marqueur)</translation>
    </message>
    <message>
        <source>Simulated wound camera (printed chessboard)</source>
        <translation>Caméra de plaie simulée (damier imprimé)</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CalibrationWizard</name>
    <message>
        <source>Calibrate the RGB-D rig (tower block)</source>
        <translation>Étalonner le dispositif RGB-D (bloc-tour)</translation>
    </message>
    <message>
        <source>Calibrate the colour rig (line-grid pattern)</source>
        <translation>Étalonner le dispositif couleur (mire à lignes)</translation>
    </message>
    <message>
        <source>Capturing, one camera after another...</source>
        <translation>Acquisition, une caméra après l&apos;autre...</translation>
    </message>
    <message>
        <source>%1: frame %2 of %3</source>
        <translation>%1 : image %2 sur %3</translation>
    </message>
    <message>
        <source>Every camera is captured and checked: press Next for the results.</source>
        <translation>Toutes les caméras sont acquises et vérifiées : appuyez sur Suivant pour les résultats.</translation>
    </message>
    <message>
        <source>Capture stopped: %1</source>
        <translation>Acquisition arrêtée : %1</translation>
    </message>
    <message>
        <source>Place the tower block</source>
        <translation>Placez le bloc-tour</translation>
    </message>
    <message>
        <source>Place the line-grid pattern</source>
        <translation>Placez la mire à lignes</translation>
    </message>
    <message>
        <source>Stand the tower block in the middle of the platform, one side turned towards each camera, so that every camera sees the five marks of its side. Nobody on the platform; keep the block still during the capture.</source>
        <translation>Posez le bloc-tour au milieu de la plateforme, une face tournée vers chaque caméra, de sorte que chaque caméra voie les cinq marques de sa face. Personne sur la plateforme ; le bloc ne doit pas bouger pendant l&apos;acquisition.</translation>
    </message>
    <message>
        <source>Put the line-grid pattern in the middle of the booth floor, its faces turned towards the cameras as on the picture. Keep the booth lit as for a scan and the pattern still during the capture.</source>
        <translation>Posez la mire à lignes au milieu du sol de la cabine, ses faces tournées vers les caméras comme sur l&apos;image. Gardez l&apos;éclairage d&apos;un examen et la mire immobile pendant l&apos;acquisition.</translation>
    </message>
    <message>
        <source>A camera passes when the mean distance of its five marks from the block drawing is at most this (RGB-D document §5.1 reports 0.95 mm)</source>
        <translation>Une caméra est acceptée quand la distance moyenne de ses cinq marques au plan du bloc ne dépasse pas cette valeur (le document RGB-D §5.1 indique 0,95 mm)</translation>
    </message>
    <message>
        <source>A camera passes when its reprojection RMS over the matched intersections is at most this</source>
        <translation>Une caméra est acceptée quand l&apos;erreur de reprojection RMS sur les intersections appariées ne dépasse pas cette valeur</translation>
    </message>
    <message>
        <source>Pass threshold</source>
        <translation>Seuil d&apos;acceptation</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Acquisition</translation>
    </message>
    <message>
        <source>%v of %m frames</source>
        <translation>%v images sur %m</translation>
    </message>
    <message>
        <source>Results per camera</source>
        <translation>Résultats par caméra</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source>Found</source>
        <translation>Trouvés</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Résidu</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Résultat</translation>
    </message>
    <message>
        <source>Retry this camera</source>
        <translation>Refaire cette caméra</translation>
    </message>
    <message>
        <source>Capture and check the selected camera again; the others are kept</source>
        <translation>Acquérir et vérifier de nouveau la caméra choisie ; les autres sont conservées</translation>
    </message>
    <message>
        <source>capturing...</source>
        <translation>acquisition...</translation>
    </message>
    <message>
        <source>not captured</source>
        <translation>non acquise</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>échec : %1</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>acceptée</translation>
    </message>
    <message>
        <source>above the threshold</source>
        <translation>au-dessus du seuil</translation>
    </message>
    <message>
        <source>Capturing...</source>
        <translation>Acquisition...</translation>
    </message>
    <message>
        <source>All %1 cameras pass (threshold %2 %3): press Finish to save.</source>
        <translation>Les %1 caméras sont acceptées (seuil %2 %3) : appuyez sur Terminer pour enregistrer.</translation>
    </message>
    <message>
        <source>%1 of %2 cameras pass; retry the others (select one, Retry).</source>
        <translation>%1 caméras sur %2 acceptées ; refaites les autres (choisissez-en une, Refaire).</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CameraPreviewGrid</name>
    <message>
        <source>connecting</source>
        <translation>connexion</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>en flux</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>arrêtée</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>déconnectée</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>en échec</translation>
    </message>
    <message>
        <source>no frames for %1 s (disconnected?)</source>
        <translation>aucune image depuis %1 s (déconnectée ?)</translation>
    </message>
    <message>
        <source>%1 fps, %2</source>
        <translation>%1 i/s, %2</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CameraPreviewTile</name>
    <message>
        <source>waiting for frames...</source>
        <translation>en attente d&apos;images...</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>déconnectée</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CaptureDialog</name>
    <message>
        <source>Capture</source>
        <translation>Acquisition</translation>
    </message>
    <message>
        <source>Please stand still on the platform: the cameras capture one after another.</source>
        <translation>Restez immobile sur la plateforme : les caméras acquièrent l&apos;une après l&apos;autre.</translation>
    </message>
    <message>
        <source>%v of %m frames</source>
        <translation>%v images sur %m</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>%1: frame %2 of %3</source>
        <translation>%1 : image %2 sur %3</translation>
    </message>
    <message>
        <source>The capture stopped.</source>
        <translation>L&apos;acquisition s&apos;est arrêtée.</translation>
    </message>
    <message>
        <source>You may step off the platform.</source>
        <translation>Vous pouvez descendre de la plateforme.</translation>
    </message>
    <message>
        <source>All frames are taken; saving them and processing continue in the background.</source>
        <translation>Toutes les images sont prises ; l&apos;enregistrement et le traitement continuent en arrière-plan.</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Fermer</translation>
    </message>
    <message>
        <source>The frames could not be saved: %1</source>
        <translation>Les images n&apos;ont pas pu être enregistrées : %1</translation>
    </message>
    <message>
        <source>Saved in %1; processing runs on the workers.</source>
        <translation>Enregistré dans %1 ; le traitement tourne en arrière-plan.</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::ChessboardPicture</name>
    <message>
        <source>%1 x %2 inner corners (red), squares %3 mm</source>
        <translation>%1 x %2 coins intérieurs (en rouge), cases de %3 mm</translation>
    </message>
    <message>
        <source>10-15 photos: straight and tilted 20-40 degrees, the board near every corner</source>
        <translation>10 à 15 photos : de face et inclinées de 20 à 40 degrés, le damier près de chaque coin</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::ChessboardWizard</name>
    <message>
        <source>Calibrate the wound camera (chessboard)</source>
        <translation>Étalonner la caméra des plaies (damier)</translation>
    </message>
    <message>
        <source>The chessboard</source>
        <translation>Le damier</translation>
    </message>
    <message>
        <source>Print the chessboard flat (no scaling), measure a square with a ruler and enter the pattern below. Take 10 to 15 photos with the camera and zoom used for the wounds: the whole board in every photo, in focus, seen straight on and tilted 20 to 40 degrees to each side, near the middle and near each corner of the frame. At least %1 photos must show the whole board.</source>
        <translation>Imprimez le damier à plat (sans mise à l&apos;échelle), mesurez une case à la règle et saisissez le motif ci-dessous. Prenez 10 à 15 photos avec la caméra et le zoom utilisés pour les plaies : le damier entier sur chaque photo, net, vu de face et incliné de 20 à 40 degrés de chaque côté, au milieu et près de chaque coin de l&apos;image. Au moins %1 photos doivent montrer le damier entier.</translation>
    </message>
    <message>
        <source>Inner corners along a row: the squares of a row minus one</source>
        <translation>Coins intérieurs le long d&apos;une ligne : les cases d&apos;une ligne moins une</translation>
    </message>
    <message>
        <source>Inner corners along a column: the squares of a column minus one</source>
        <translation>Coins intérieurs le long d&apos;une colonne : les cases d&apos;une colonne moins une</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Side of one printed square, measured on the print</source>
        <translation>Côté d&apos;une case imprimée, mesuré sur l&apos;impression</translation>
    </message>
    <message>
        <source>Inner corners, square side</source>
        <translation>Coins intérieurs, côté de case</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>The calibration passes when its RMS reprojection error over every corner is at most this (good photos give 0.2-0.5 px)</source>
        <translation>L&apos;étalonnage est accepté lorsque son erreur de reprojection RMS sur tous les coins ne dépasse pas cette valeur (de bonnes photos donnent 0,2 à 0,5 px)</translation>
    </message>
    <message>
        <source>Pass threshold (RMS)</source>
        <translation>Seuil d&apos;acceptation (RMS)</translation>
    </message>
    <message>
        <source>Wide-angle lens (third radial coefficient k3)</source>
        <translation>Objectif grand angle (troisième coefficient radial k3)</translation>
    </message>
    <message>
        <source>Square pixels (fx = fy)</source>
        <translation>Pixels carrés (fx = fy)</translation>
    </message>
    <message>
        <source>Lens model</source>
        <translation>Modèle d&apos;objectif</translation>
    </message>
    <message>
        <source>Chessboard photos</source>
        <translation>Photos du damier</translation>
    </message>
    <message>
        <source>Photo</source>
        <translation>Photo</translation>
    </message>
    <message>
        <source>Board</source>
        <translation>Damier</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>Coins</translation>
    </message>
    <message>
        <source>Add photos...</source>
        <translation>Ajouter des photos...</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Capturer</translation>
    </message>
    <message>
        <source>Take the camera&apos;s current frame as a calibration photo</source>
        <translation>Prendre l&apos;image actuelle de la caméra comme photo d&apos;étalonnage</translation>
    </message>
    <message>
        <source>Drop</source>
        <translation>Écarter</translation>
    </message>
    <message>
        <source>Leave the selected photo out</source>
        <translation>Laisser de côté la photo sélectionnée</translation>
    </message>
    <message>
        <source>Live view of %1</source>
        <translation>Vue en direct de %1</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</source>
        <translation>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</translation>
    </message>
    <message>
        <source>Calibration result</source>
        <translation>Résultat de l&apos;étalonnage</translation>
    </message>
    <message>
        <source>Reprojection error</source>
        <translation>Erreur de reprojection</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Résultat</translation>
    </message>
    <message>
        <source>Drop this photo</source>
        <translation>Écarter cette photo</translation>
    </message>
    <message>
        <source>Leave the selected photo out and calibrate again</source>
        <translation>Laisser de côté la photo sélectionnée et étalonner à nouveau</translation>
    </message>
    <message>
        <source>Retry this photo</source>
        <translation>Refaire cette photo</translation>
    </message>
    <message>
        <source>Replace the selected photo by a new capture (or another file) and calibrate again</source>
        <translation>Remplacer la photo sélectionnée par une nouvelle capture (ou un autre fichier) et étalonner à nouveau</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Parcourir...</translation>
    </message>
    <message>
        <source>Save camera file as</source>
        <translation>Enregistrer le fichier caméra sous</translation>
    </message>
    <message>
        <source>Camera file</source>
        <translation>Fichier caméra</translation>
    </message>
    <message>
        <source>Camera (*.json)</source>
        <translation>Caméra (*.json)</translation>
    </message>
    <message>
        <source>No frame from the camera yet; wait for the live view, then capture.</source>
        <translation>Aucune image de la caméra pour l&apos;instant ; attendez la vue en direct, puis capturez.</translation>
    </message>
    <message>
        <source>Cannot create %1; choose a folder you may write to.</source>
        <translation>Impossible de créer %1 ; choisissez un dossier où vous pouvez écrire.</translation>
    </message>
    <message>
        <source>Captured %1</source>
        <translation>%1 capturée</translation>
    </message>
    <message>
        <source>Replace the photo</source>
        <translation>Remplacer la photo</translation>
    </message>
    <message>
        <source>Looking for the board...</source>
        <translation>Recherche du damier...</translation>
    </message>
    <message>
        <source>%1: all %2 inner corners found (sharpness %3)</source>
        <translation>%1 : les %2 coins intérieurs ont été trouvés (netteté %3)</translation>
    </message>
    <message>
        <source>%1: board not found: %2</source>
        <translation>%1 : damier non trouvé : %2</translation>
    </message>
    <message>
        <source>detecting...</source>
        <translation>détection...</translation>
    </message>
    <message>
        <source>found</source>
        <translation>trouvé</translation>
    </message>
    <message>
        <source>not found</source>
        <translation>non trouvé</translation>
    </message>
    <message>
        <source>Looking for the board in %1 photos...</source>
        <translation>Recherche du damier dans %1 photos...</translation>
    </message>
    <message>
        <source>Board found in %1 of %2 photos: press Next to calibrate.</source>
        <translation>Damier trouvé sur %1 des %2 photos : appuyez sur Suivant pour étalonner.</translation>
    </message>
    <message>
        <source>Board found in %1 of %2 photos; at least %3 are needed (10-15 advised).</source>
        <translation>Damier trouvé sur %1 des %2 photos ; il en faut au moins %3 (10 à 15 conseillées).</translation>
    </message>
    <message>
        <source>not used: board not found</source>
        <translation>non utilisée : damier non trouvé</translation>
    </message>
    <message>
        <source>calibrating...</source>
        <translation>étalonnage...</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>above the threshold: drop or retry</source>
        <translation>au-dessus du seuil : écarter ou refaire</translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation>Étalonnage...</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>Non étalonné : %1</translation>
    </message>
    <message>
        <source>fx %1 px, fy %2 px, centre (%3, %4) px, k1 %5, k2 %6</source>
        <translation>fx %1 px, fy %2 px, centre (%3, %4) px, k1 %5, k2 %6</translation>
    </message>
    <message>
        <source>RMS %1 px from %2 photos: pass (threshold %3 px). %4. Press Finish to save.</source>
        <translation>RMS %1 px sur %2 photos : accepté (seuil %3 px). %4. Appuyez sur Terminer pour enregistrer.</translation>
    </message>
    <message>
        <source>RMS %1 px from %2 photos: above the threshold %3 px. Drop or retry the photos with the largest errors.</source>
        <translation>RMS %1 px sur %2 photos : au-dessus du seuil de %3 px. Écartez ou refaites les photos aux erreurs les plus grandes.</translation>
    </message>
    <message>
        <source>%1 already exists. Replace this camera file?</source>
        <translation>%1 existe déjà. Remplacer ce fichier caméra ?</translation>
    </message>
    <message>
        <source>Not saved: %1 is kept. Choose another file name.</source>
        <translation>Non enregistré : %1 est conservé. Choisissez un autre nom de fichier.</translation>
    </message>
    <message>
        <source>cannot create %1; choose a folder you may write to</source>
        <translation>impossible de créer %1 ; choisissez un dossier où vous pouvez écrire</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::DetectionOverlay</name>
    <message>
        <source>no image</source>
        <translation>pas d&apos;image</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::FollowUpChart</name>
    <message>
        <source>days since the first visit</source>
        <translation>jours depuis la première visite</translation>
    </message>
    <message>
        <source>No values recorded for this metric yet.</source>
        <translation>Aucune valeur enregistrée pour cette mesure.</translation>
    </message>
    <message numerus="yes">
        <source>%n visit(s); last: %1 %2 on day %3</source>
        <translation>
            <numerusform>%n visite ; dernière : %1 %2 au jour %3</numerusform>
            <numerusform>%n visites ; dernière : %1 %2 au jour %3</numerusform>
        </translation>
    </message>
    <message>
        <source>, %1 % from the first visit</source>
        <translation>, %1 % depuis la première visite</translation>
    </message>
    <message>
        <source>Area reduction at 4 weeks (day %1): %2 % (%3 the %4 % predictor of healing)</source>
        <translation>Réduction de surface à 4 semaines (jour %1) : %2 % (%3 le seuil prédictif de cicatrisation de %4 %)</translation>
    </message>
    <message>
        <source>meets</source>
        <translation>atteint</translation>
    </message>
    <message>
        <source>below</source>
        <translation>sous</translation>
    </message>
    <message>
        <source>Area reduction at 4 weeks: not available (%1)</source>
        <translation>Réduction de surface à 4 semaines : non disponible (%1)</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::FramingGuideView</name>
    <message>
        <source>waiting for the camera...</source>
        <translation>en attente de la caméra...</translation>
    </message>
    <message>
        <source>wound</source>
        <translation>plaie</translation>
    </message>
    <message>
        <source>marker</source>
        <translation>marqueur</translation>
    </message>
    <message>
        <source>sharp (%1)</source>
        <translation>net (%1)</translation>
    </message>
    <message>
        <source>blurred (%1 &lt; %2)</source>
        <translation>flou (%1 &lt; %2)</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::MeasurementTable</name>
    <message>
        <source>Measurement</source>
        <translation>Mesure</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Gauche</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Droit</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unité</translation>
    </message>
    <message>
        <source>Double-click a value to type it by hand; Delete resets it to the computed value. Bold on a tinted cell: edited by hand; italic: recomputed from moved landmarks.</source>
        <translation>Double-cliquez sur une valeur pour la saisir à la main ; Suppr la remet à la valeur calculée. Gras sur fond teinté : saisie à la main ; italique : recalculée à partir de repères déplacés.</translation>
    </message>
    <message>
        <source>Reset to automatic</source>
        <translation>Remettre en automatique</translation>
    </message>
    <message>
        <source>Edited by hand (computed: %1 %2)</source>
        <translation>Saisie à la main (calculée : %1 %2)</translation>
    </message>
    <message>
        <source>Recomputed from moved landmarks</source>
        <translation>Recalculée à partir de repères déplacés</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatique</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a positive number of millimetres; type e.g. 231.5.</source>
        <translation>« %1 » n&apos;est pas un nombre positif de millimètres ; tapez par exemple 231,5.</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::OptionsForm</name>
    <message>
        <source>Select a stage in the stage list to change its options.</source>
        <translation>Sélectionnez une étape dans la liste pour modifier ses options.</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Valeurs par défaut</translation>
    </message>
    <message>
        <source>Put every option of this stage back to its default (not applied until Apply and re-run).</source>
        <translation>Remet chaque option de cette étape à sa valeur par défaut (appliqué seulement par « Appliquer et relancer »).</translation>
    </message>
    <message>
        <source>Apply and re-run</source>
        <translation>Appliquer et relancer</translation>
    </message>
    <message>
        <source>Use these options and re-run this stage and the stages after it.</source>
        <translation>Utiliser ces options et relancer cette étape et les suivantes.</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Plage</translation>
    </message>
    <message>
        <source>%1: this stage has no options.</source>
        <translation>%1 : cette étape n&apos;a pas d&apos;options.</translation>
    </message>
    <message>
        <source>Options of %1</source>
        <translation>Options de %1</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::PlacementPicture</name>
    <message>
        <source>Top view</source>
        <translation>Vue de dessus</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::SegmentationView</name>
    <message>
        <source>No segmentation yet: the overlays appear when the segmentation stage has run.</source>
        <translation>Pas encore de segmentation : les superpositions apparaissent quand l&apos;étape de segmentation a été exécutée.</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::VtkView</name>
    <message>
        <source>3D view</source>
        <translation>Vue 3D</translation>
    </message>
    <message>
        <source>Left drag rotates, middle or Shift+left drag pans, wheel or right drag zooms, R fits the view.</source>
        <translation>Glisser avec le bouton gauche pour faire pivoter, avec le bouton du milieu ou Maj+gauche pour déplacer, molette ou glisser avec le bouton droit pour zoomer, R ajuste la vue.</translation>
    </message>
    <message>
        <source>No 3D view: %1</source>
        <translation>Pas de vue 3D : %1</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundCaptureDialog</name>
    <message>
        <source>Capture wound photos</source>
        <translation>Capturer des photos de plaie</translation>
    </message>
    <message>
        <source>Put the wound inside the white rectangle and the printed marker inside the yellow box, on the skin beside the wound, 15-30 cm from the lens.</source>
        <translation>Placez la plaie dans le rectangle blanc et le marqueur imprimé dans le cadre jaune, sur la peau à côté de la plaie, à 15-30 cm de l&apos;objectif.</translation>
    </message>
    <message>
        <source>Start again</source>
        <translation>Recommencer</translation>
    </message>
    <message>
        <source>Forget the photos taken and take photo 1 again</source>
        <translation>Oublier les photos prises et reprendre la photo 1</translation>
    </message>
    <message>
        <source>Use these photos</source>
        <translation>Utiliser ces photos</translation>
    </message>
    <message>
        <source>No frame from the camera yet; check that it is connected.</source>
        <translation>Aucune image de la caméra pour l&apos;instant ; vérifiez qu&apos;elle est connectée.</translation>
    </message>
    <message>
        <source>The frame is blurred (sharpness %1 &lt; %2): hold the camera still and let it focus, then take the photo.</source>
        <translation>L&apos;image est floue (netteté %1 &lt; %2) : tenez la caméra immobile et laissez-la faire la mise au point, puis prenez la photo.</translation>
    </message>
    <message>
        <source>Cannot create %1; choose a folder you may write to.</source>
        <translation>Impossible de créer %1 ; choisissez un dossier où vous pouvez écrire.</translation>
    </message>
    <message>
        <source>Take photo 1</source>
        <translation>Prendre la photo 1</translation>
    </message>
    <message>
        <source>Take photo 2</source>
        <translation>Prendre la photo 2</translation>
    </message>
    <message>
        <source>Sharpness: no frame yet</source>
        <translation>Netteté : pas encore d&apos;image</translation>
    </message>
    <message>
        <source>Sharpness %1: blurred (below %2); hold still, let the camera focus</source>
        <translation>Netteté %1 : floue (sous %2) ; restez immobile, laissez la caméra faire la mise au point</translation>
    </message>
    <message>
        <source>Sharpness %1: sharp (threshold %2)</source>
        <translation>Netteté %1 : nette (seuil %2)</translation>
    </message>
    <message>
        <source>Frame the wound in the rectangle and the marker in the box, hold still, then take photo 1.</source>
        <translation>Cadrez la plaie dans le rectangle et le marqueur dans le cadre, restez immobile, puis prenez la photo 1.</translation>
    </message>
    <message>
        <source>Photo 1 taken. Now move the camera 3-5 cm sideways (10-20 degrees around the wound), keep the wound in the rectangle, and take photo 2.</source>
        <translation>Photo 1 prise. Déplacez maintenant la caméra de 3 à 5 cm sur le côté (10 à 20 degrés autour de la plaie), gardez la plaie dans le rectangle et prenez la photo 2.</translation>
    </message>
    <message>
        <source>Both photos taken: use them, or start again.</source>
        <translation>Les deux photos sont prises : utilisez-les ou recommencez.</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundImageView</name>
    <message>
        <source>polygon add</source>
        <translation>polygone ajout</translation>
    </message>
    <message>
        <source>polygon subtract</source>
        <translation>polygone retrait</translation>
    </message>
    <message>
        <source>brush add</source>
        <translation>pinceau ajout</translation>
    </message>
    <message>
        <source>brush erase</source>
        <translation>pinceau effacement</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundImportDialog</name>
    <message>
        <source>Browse...</source>
        <translation>Parcourir...</translation>
    </message>
    <message>
        <source>Import wound photos</source>
        <translation>Importer des photos de plaie</translation>
    </message>
    <message>
        <source>Two or more photos of the wound, 10-20 degrees apart; the first is the one reviewed.</source>
        <translation>Au moins deux photos de la plaie, à 10-20 degrés d&apos;écart ; la première est celle examinée.</translation>
    </message>
    <message>
        <source>Add photos...</source>
        <translation>Ajouter des photos...</translation>
    </message>
    <message>
        <source>Wound photos</source>
        <translation>Photos de la plaie</translation>
    </message>
    <message>
        <source>Images (*.jpg *.jpeg *.png)</source>
        <translation>Images (*.jpg *.jpeg *.png)</translation>
    </message>
    <message>
        <source>Photos</source>
        <translation>Photos</translation>
    </message>
    <message>
        <source>Camera file</source>
        <translation>Fichier de caméra</translation>
    </message>
    <message>
        <source>Chessboard photos (calibrated when the pipeline runs)</source>
        <translation>Photos du damier (étalonnées à l&apos;exécution du pipeline)</translation>
    </message>
    <message>
        <source>Camera (*.json)</source>
        <translation>Caméra (*.json)</translation>
    </message>
    <message>
        <source>Folder of chessboard photos</source>
        <translation>Dossier des photos du damier</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Inner corners along a row and a column, and the side of a square</source>
        <translation>Coins intérieurs le long d&apos;une ligne et d&apos;une colonne, et côté d&apos;une case</translation>
    </message>
    <message>
        <source>Chessboard pattern</source>
        <translation>Mire en damier</translation>
    </message>
    <message>
        <source>Printed side of the ArUco marker (DICT_4X4_50, id 0) beside the wound; 0: no marker, the measurements are then relative only.</source>
        <translation>Côté imprimé du marqueur ArUco (DICT_4X4_50, id 0) à côté de la plaie ; 0 : pas de marqueur, les mesures sont alors seulement relatives.</translation>
    </message>
    <message>
        <source>Marker side</source>
        <translation>Côté du marqueur</translation>
    </message>
    <message>
        <source>New session folder</source>
        <translation>Dossier de la nouvelle session</translation>
    </message>
    <message>
        <source>Add two or more photos of the wound.</source>
        <translation>Ajoutez au moins deux photos de la plaie.</translation>
    </message>
    <message>
        <source>Choose the camera file or the folder of chessboard photos.</source>
        <translation>Choisissez le fichier de caméra ou le dossier des photos du damier.</translation>
    </message>
    <message>
        <source>Choose an empty folder for the new session.</source>
        <translation>Choisissez un dossier vide pour la nouvelle session.</translation>
    </message>
    <message>
        <source>Capture from camera...</source>
        <translation>Capturer avec la caméra...</translation>
    </message>
    <message>
        <source>Take photo 1 and photo 2 with a connected camera, with a framing guide and a sharpness check</source>
        <translation>Prendre la photo 1 et la photo 2 avec une caméra connectée, avec un guide de cadrage et un contrôle de netteté</translation>
    </message>
    <message>
        <source>Make calibration...</source>
        <translation>Créer un étalonnage...</translation>
    </message>
    <message>
        <source>Calibrate the camera with the chessboard wizard and use the camera file it saves</source>
        <translation>Étalonner la caméra avec l&apos;assistant du damier et utiliser le fichier caméra qu&apos;il enregistre</translation>
    </message>
    <message>
        <source>date not recorded</source>
        <translation>date non enregistrée</translation>
    </message>
    <message>
        <source>Calibrated %1, RMS %2 px (%3), %4 x %5 px, %6 photos</source>
        <translation>Étalonné le %1, RMS %2 px (%3), %4 x %5 px, %6 photos</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>non enregistré</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>accepté</translation>
    </message>
    <message>
        <source>above %1 px</source>
        <translation>au-dessus de %1 px</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundMeasurementsPanel</name>
    <message>
        <source>Measurement</source>
        <translation>Mesure</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valeur</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unité</translation>
    </message>
    <message>
        <source>Not assessed</source>
        <translation>Non évalué</translation>
    </message>
    <message>
        <source>1 - under control</source>
        <translation>1 - maîtrisé</translation>
    </message>
    <message>
        <source>2 - partially controlled</source>
        <translation>2 - partiellement maîtrisé</translation>
    </message>
    <message>
        <source>3 - out of control</source>
        <translation>3 - non maîtrisé</translation>
    </message>
    <message>
        <source>Exudate score, entered by the clinician (domain.md): 1 under control, 2 partially controlled, 3 out of control.</source>
        <translation>Score d&apos;exsudat, saisi par le clinicien (domain.md) : 1 maîtrisé, 2 partiellement maîtrisé, 3 non maîtrisé.</translation>
    </message>
    <message>
        <source>Exudate score</source>
        <translation>Score d&apos;exsudat</translation>
    </message>
    <message>
        <source>Relative only: no scale source (no marker of known size seen), so no mm, cm² or cm³. %1</source>
        <translation>Relatif seulement : aucune source d&apos;échelle (aucun marqueur de taille connue vu), donc ni mm, ni cm², ni cm³. %1</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundReviewPanel</name>
    <message>
        <source>View</source>
        <translation>Vue</translation>
    </message>
    <message>
        <source>No editing (V)</source>
        <translation>Pas de modification (V)</translation>
    </message>
    <message>
        <source>Brush +</source>
        <translation>Pinceau +</translation>
    </message>
    <message>
        <source>Brush: paint to add to the wound (B)</source>
        <translation>Pinceau : peindre pour ajouter à la plaie (B)</translation>
    </message>
    <message>
        <source>Brush -</source>
        <translation>Pinceau -</translation>
    </message>
    <message>
        <source>Brush: paint to erase from the wound (E)</source>
        <translation>Pinceau : peindre pour retirer de la plaie (E)</translation>
    </message>
    <message>
        <source>Polygon +</source>
        <translation>Polygone +</translation>
    </message>
    <message>
        <source>Polygon: click the vertices, click the first one again (or double-click, Enter) to add it (P)</source>
        <translation>Polygone : cliquez les sommets, puis de nouveau le premier (ou double-clic, Entrée) pour l&apos;ajouter (P)</translation>
    </message>
    <message>
        <source>Polygon -</source>
        <translation>Polygone -</translation>
    </message>
    <message>
        <source>Polygon: click the vertices, click the first one again (or double-click, Enter) to subtract it (Shift+P)</source>
        <translation>Polygone : cliquez les sommets, puis de nouveau le premier (ou double-clic, Entrée) pour le retirer (Maj+P)</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Rayon</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Brush radius in photo pixels</source>
        <translation>Rayon du pinceau en pixels de la photo</translation>
    </message>
    <message>
        <source>Outline</source>
        <translation>Contour</translation>
    </message>
    <message>
        <source>Tissue map</source>
        <translation>Carte des tissus</translation>
    </message>
    <message>
        <source>3D: texture</source>
        <translation>3D : texture</translation>
    </message>
    <message>
        <source>3D: depth map</source>
        <translation>3D : carte de profondeur</translation>
    </message>
    <message>
        <source>3D: boundary</source>
        <translation>3D : contour</translation>
    </message>
</context>
</TS>
